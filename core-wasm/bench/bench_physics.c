// Physics bench: the swordsman's tick, a crowd of 100, a 10-second move re-simulated
// from scratch, and the solver's quality on the bench move (joint drift, limit
// overshoot, energy drift of a limp figure). Built natively and for wasm32-wasi from
// this one file (tests/bench/physics.ts runs both and prints the table); prints one JSON
// object. `--hash` prints only the determinism scenario's hash (make check-determinism).
#define _POSIX_C_SOURCE 199309L
#include "phys_scenes.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

static double ww_Now(void)
{
	struct timespec t;
	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t); // CPU time: this machine is shared, wall time is not the code's
	return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static wwContext* ww_Context(void)
{
	wwContextDef def = wwDefaultContextDef();
	return wwCreateContext(&def);
}

// Mean microseconds per tick of `count` swinging characters, best of `rounds` runs of
// `ticks` ticks (after the same number untimed).
static double ww_TimeCrowd(int32_t count, int32_t substeps, int32_t ticks, int rounds)
{
	wwContext* context = ww_Context();
	double best = 1e300;
	for (int r = 0; r < rounds; ++r)
	{
		wwPhysWorld* w = wwPhysScene_CrowdSubsteps(context, count, NULL, substeps);
		if (!w)
			return -1.0;
		for (int32_t t = 0; t < ticks; ++t)
		{
			for (int32_t c = 0; c < count; ++c)
				wwPhysScene_SetSwing(w, c, t / 60.0, 1.0);
			wwPhysWorld_Step(w);
		}
		double start = ww_Now();
		for (int32_t t = ticks; t < 2 * ticks; ++t)
		{
			for (int32_t c = 0; c < count; ++c)
				wwPhysScene_SetSwing(w, c, t / 60.0, 1.0);
			wwPhysWorld_Step(w);
		}
		double us = (ww_Now() - start) * 1e6 / ticks;
		best = us < best ? us : best;
		wwDestroyPhysWorld(w);
	}
	wwDestroyContext(context);
	return best;
}

// A 10-second move from scratch: create the world and the character, play 600 ticks.
static double ww_TimeResim(int rounds, uint64_t* hash)
{
	wwContext* context = ww_Context();
	double best = 1e300;
	for (int r = 0; r < rounds; ++r)
	{
		double start = ww_Now();
		wwPhysWorld* w = wwPhysScene_Crowd(context, 1, NULL);
		for (int32_t t = 0; t < 600; ++t)
		{
			wwPhysScene_SetSwing(w, 0, t / 60.0, 1.0);
			wwPhysWorld_Step(w);
		}
		double ms = (ww_Now() - start) * 1e3;
		*hash = wwPhysWorld_Hash(w);
		best = ms < best ? ms : best;
		wwDestroyPhysWorld(w);
	}
	wwDestroyContext(context);
	return best;
}

// The bench move's joint quality: largest anchor gap and limit excess over 10 s, and
// the largest drive effort reached.
static void ww_Quality(double* gap, double* excess, double* tipSpeed)
{
	wwContext* context = ww_Context();
	wwPhysWorld* w = wwPhysScene_Crowd(context, 1, NULL);
	*gap = *excess = *tipSpeed = 0.0;
	wwVec3 prev = wwCharacter_GetSwordTip(w, 0);
	for (int32_t t = 0; t < 600; ++t)
	{
		wwPhysScene_SetSwing(w, 0, t / 60.0, 1.0);
		wwPhysWorld_Step(w);
		for (int32_t j = 0; j < wwPhysWorld_GetJointCount(w); ++j)
		{
			wwJointStats s = wwPhysWorld_GetJointStats(w, j);
			*gap = s.anchorGap > *gap ? s.anchorGap : *gap;
			*excess = s.limitExcess > *excess ? s.limitExcess : *excess;
		}
		wwVec3 tip = wwCharacter_GetSwordTip(w, 0);
		double dx = tip.x - prev.x, dy = tip.y - prev.y, dz = tip.z - prev.z;
		double v = sqrt(dx * dx + dy * dy + dz * dz) * 60.0;
		*tipSpeed = v > *tipSpeed ? v : *tipSpeed;
		prev = tip;
	}
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
}

// A limp figure (no drives, no gravity, no floor) set spinning and flailing: its
// kinetic energy after 10 s over the start (joints and limits must not add energy).
static double ww_EnergyDrift(void)
{
	wwContext* context = ww_Context();
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	def.gravity = (wwVec3){ 0, 0, 0 };
	wwPhysWorld* w = wwCreatePhysWorld(context, &def);
	wwCharacterDef cd = wwDefaultCharacterDef();
	cd.balance = false;
	cd.floorHeight = -100.0;
	wwCreateCharacter(w, &cd);
	wwCharacter_SetFloorHeight(w, 0, -1000.0);
	for (int32_t j = 0; j < wwPhysWorld_GetJointCount(w); ++j)
		wwPhysWorld_SetJointMaxTorque(w, j, 0.0);
	for (int32_t b = 0; b < wwPhysWorld_GetBodyCount(w); ++b)
	{
		wwBodyState s = wwPhysWorld_GetBody(w, b);
		s.angularVelocity = (wwVec3){ 1.0, 2.0, 0.5 };
		s.linearVelocity = (wwVec3){ 0.3 * (b % 3), -0.2 * (b % 2), 0.1 * b };
		wwPhysWorld_SetBody(w, b, &s);
	}
	double e0 = 0.0, e1 = 0.0;
	for (int32_t b = 0; b < wwPhysWorld_GetBodyCount(w); ++b)
		e0 += wwPhysWorld_GetBodyKineticEnergy(w, b);
	// Strength is re-applied each tick by the character; keep the drives off.
	for (int32_t t = 0; t < 600; ++t)
	{
		wwCharacter_SetStrength(w, 0, 1e-12);
		wwPhysWorld_Step(w);
	}
	for (int32_t b = 0; b < wwPhysWorld_GetBodyCount(w); ++b)
		e1 += wwPhysWorld_GetBodyKineticEnergy(w, b);
	wwDestroyPhysWorld(w);
	wwDestroyContext(context);
	return e1 / e0;
}

int main(int argc, char** argv)
{
	if (argc > 1 && strcmp(argv[1], "--hash") == 0)
	{
		wwContext* context = ww_Context();
		printf("%016llx\n", (unsigned long long)wwPhysScene_DeterminismHash(context, 3, 600));
		wwDestroyContext(context);
		return 0;
	}
	// Untimed first: under Node the wasm engine compiles the step's optimised code on
	// background threads after its first calls, and their CPU time counts in this
	// process's clock; the first row took it (up to twice its steady figure) until this.
	ww_TimeCrowd(1, 4, 300, 5);
	double one = ww_TimeCrowd(1, 4, 300, 5);
	double oneSubstep = ww_TimeCrowd(1, 1, 300, 5);
	double crowd = ww_TimeCrowd(100, 4, 30, 2);
	uint64_t hash = 0;
	double resim = ww_TimeResim(5, &hash);
	double gap, excess, tipSpeed;
	ww_Quality(&gap, &excess, &tipSpeed);
	double energy = ww_EnergyDrift();
	wwContext* context = ww_Context();
	uint64_t determinism = wwPhysScene_DeterminismHash(context, 3, 600);
	wwDestroyContext(context);
	printf("{\"characterTickUs\":%.3f,\"characterTickOneSubstepUs\":%.3f,\"crowd100TickMs\":%.4f,\"resim10sMs\":%.3f,"
		   "\"maxAnchorGapMm\":%.4f,\"maxLimitExcessDeg\":%.4f,\"maxTipSpeed\":%.3f,\"limpEnergyRatio\":%.6f,"
		   "\"resimHash\":\"%016llx\",\"determinismHash\":\"%016llx\"}\n",
		one, oneSubstep, crowd / 1000.0, resim, gap * 1000.0, excess * 180.0 / 3.14159265358979323846, tipSpeed, energy,
		(unsigned long long)hash, (unsigned long long)determinism);
	return 0;
}
