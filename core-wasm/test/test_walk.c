// Walk mode: a first-person walker moved by the core, stepping, falling, blocked by
// high steps and low ceilings, crossing portals, at arm's length from walls.
#include "scenes.h"
#include "test_macros.h"
#include "ww/level.h"

#include <stdlib.h>

// Sector 0: room 0..256 x 0..256, floor 0, ceiling 128.
// Sector 1: east 256..384, floor 16 (a climbable step), ceiling 128.
// Sector 2: further east 384..512, floor 48 (32 above sector 1: too high), ceiling 128.
// Sector 3: north 0..256 x 256..384, floor 0, ceiling 40 (lower than the walker).
// Every shared side is a portal (neighbors set on both loops, in opposite directions).
static uint8_t* walkScene(size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	int32_t s0[] = { 0, 0, 256, 0, 256, 256, 0, 256 };
	int32_t n0[] = { -1, 1, 3, -1 };
	int32_t s1[] = { 256, 0, 384, 0, 384, 256, 256, 256 };
	int32_t n1[] = { -1, 2, -1, 0 };
	int32_t s2[] = { 384, 0, 512, 0, 512, 256, 384, 256 };
	int32_t n2[] = { -1, -1, -1, 1 };
	int32_t s3[] = { 0, 256, 256, 256, 256, 384, 0, 384 };
	int32_t n3[] = { 0, -1, -1, -1 };
	wwScene_BeginSector(&b, 0, 128, 200);
	wwScene_AddLoop(&b, s0, 4, n0, NULL);
	wwScene_BeginSector(&b, 16, 128, 200);
	wwScene_AddLoop(&b, s1, 4, n1, NULL);
	wwScene_BeginSector(&b, 48, 128, 200);
	wwScene_AddLoop(&b, s2, 4, n2, NULL);
	wwScene_BeginSector(&b, 0, 40, 200);
	wwScene_AddLoop(&b, s3, 4, n3, NULL);
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

typedef struct WalkFixture
{
	wwContext* context;
	wwLevelId level;
	uint8_t* blob;
} WalkFixture;

static WalkFixture openWalk(void)
{
	WalkFixture f;
	size_t size;
	f.blob = walkScene(&size);
	wwContextDef cdef = wwDefaultContextDef();
	f.context = wwCreateContext(&cdef);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = f.blob;
	def.size = size;
	wwLoadResult r;
	f.level = wwCreateLevel(f.context, &def, &r);
	return f;
}

static void closeWalk(WalkFixture* f)
{
	wwDestroyLevel(f->context, f->level);
	wwDestroyContext(f->context);
	free(f->blob);
}

static wwWalkerState standAt(double x, double y, double feet)
{
	wwWalkerState s = { { x, y }, feet, 0.0, -1, false, 0 };
	return s;
}

// Walks in straight steps of (dx, dy) for n ticks at 60 Hz.
static int walk(WalkFixture* f, wwWalkerState* s, double dx, double dy, int n)
{
	wwWalkerDef def = wwDefaultWalkerDef();
	for (int i = 0; i < n; ++i)
		ENSURE(wwLevel_Walk(f->context, f->level, &def, s, wwMakeVec2(dx, dy), 1.0 / 60.0));
	return 0;
}

static int stepsUpAndCrossesPortals(void)
{
	WalkFixture f = openWalk();
	ENSURE(wwLevel_IsValid(f.context, f.level));
	wwWalkerState s = standAt(200, 128, 0);
	ENSURE(walk(&f, &s, 4, 0, 30) == 0); // 120 units east: across the portal at x = 256
	ENSURE_EQ_INT(s.sector, 1);
	ENSURE_NEAR(s.feet, 16, 1e-12); // stepped up 16
	ENSURE(s.onGround);
	closeWalk(&f);
	return 0;
}

static int highStepIsAWall(void)
{
	WalkFixture f = openWalk();
	wwWalkerState s = standAt(300, 128, 16);
	ENSURE(walk(&f, &s, 4, 1, 60) == 0); // east, slightly north
	ENSURE_EQ_INT(s.sector, 1); // never entered sector 2 (32 up)
	ENSURE(s.position.x <= 384 - 16 + 1e-9); // held at arm's length from the step
	ENSURE(s.position.x >= 384 - 16 - 1e-6);
	ENSURE(s.position.y > 128 + 40); // and slid north along it
	closeWalk(&f);
	return 0;
}

static int lowCeilingIsAWall(void)
{
	WalkFixture f = openWalk();
	wwWalkerState s = standAt(128, 200, 0);
	ENSURE(walk(&f, &s, 0, 4, 40) == 0); // north toward the 40-high crawlspace
	ENSURE_EQ_INT(s.sector, 0);
	ENSURE_NEAR(s.position.y, 256 - 16, 1e-6);
	closeWalk(&f);
	return 0;
}

static int fallsOffALedge(void)
{
	WalkFixture f = openWalk();
	wwWalkerState s = standAt(270, 128, 16);
	ENSURE(walk(&f, &s, -4, 0, 10) == 0); // west, off the 16-unit ledge into sector 0
	ENSURE_EQ_INT(s.sector, 0);
	ENSURE(s.feet > 0.0 && !s.onGround); // still falling after a few ticks...
	ENSURE(s.verticalSpeed < 0.0);
	ENSURE(walk(&f, &s, 0, 0, 30) == 0);
	ENSURE_NEAR(s.feet, 0, 1e-12); // ...then lands
	ENSURE(s.onGround && s.verticalSpeed == 0.0);
	closeWalk(&f);
	return 0;
}

static int keepsArmsLengthFromWalls(void)
{
	WalkFixture f = openWalk();
	wwWalkerState s = standAt(128, 128, 0);
	ENSURE(walk(&f, &s, -3, -5, 80) == 0); // into the south-west corner
	ENSURE_NEAR(s.position.x, 16, 1e-6);
	ENSURE_NEAR(s.position.y, 16, 1e-6);
	ENSURE(s.contacts > 0);
	closeWalk(&f);
	return 0;
}

static int refusesBadInput(void)
{
	WalkFixture f = openWalk();
	wwWalkerDef def = wwDefaultWalkerDef();
	wwWalkerState s = standAt(128, 128, 0);
	ENSURE(!wwLevel_Walk(f.context, f.level, &def, &s, wwMakeVec2(NAN, 0), 1.0 / 60.0));
	ENSURE(!wwLevel_Walk(f.context, f.level, NULL, &s, wwMakeVec2(1, 0), 1.0 / 60.0));
	ENSURE(!wwLevel_Walk(f.context, wwNullLevelId, &def, &s, wwMakeVec2(1, 0), 1.0 / 60.0));
	wwWalkerState outside = standAt(-500, -500, 0);
	ENSURE(wwLevel_Walk(f.context, f.level, &def, &outside, wwMakeVec2(10, 0), 1.0 / 60.0));
	ENSURE(outside.sector == -1 && outside.position.x == -500); // nothing to stand on: no move
	closeWalk(&f);
	return 0;
}

int test_walk(void)
{
	RUN_TEST(stepsUpAndCrossesPortals);
	RUN_TEST(highStepIsAWall);
	RUN_TEST(lowCeilingIsAWall);
	RUN_TEST(fallsOffALedge);
	RUN_TEST(keepsArmsLengthFromWalls);
	RUN_TEST(refusesBadInput);
	return 0;
}
