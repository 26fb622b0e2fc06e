// Small helpers for the unit tests: a context, a level from rectangles, a world.
#pragma once

#include "test_macros.h"
#include "unit_scenes.h"
#include "ww/world.h"

#include <stdlib.h>

typedef struct UnitFixture
{
	wwContext* context;
	wwLevelId level;
	wwWorldId world;
	uint8_t* blob;
} UnitFixture;

static inline wwLevelId fixtureLevel(wwContext* c, const wwRect* rects, uint32_t n, uint8_t** blob)
{
	size_t size;
	*blob = wwSceneFromRects(rects, n, &size);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = *blob;
	def.size = size;
	wwLoadResult r;
	return wwCreateLevel(c, &def, &r);
}

// A fixture on a level blob (any scene builder's); the fixture frees the blob.
static inline UnitFixture openBlob(uint8_t* blob, size_t size)
{
	UnitFixture f;
	wwContextDef cdef = wwDefaultContextDef();
	f.context = wwCreateContext(&cdef);
	f.blob = blob;
	wwLevelDef ld = wwDefaultLevelDef();
	ld.blob = blob;
	ld.size = size;
	wwLoadResult r;
	f.level = wwCreateLevel(f.context, &ld, &r);
	wwWorldDef wd = wwDefaultWorldDef();
	wd.level = f.level;
	f.world = wwCreateWorld(f.context, &wd);
	return f;
}

static inline UnitFixture openFixture(const wwRect* rects, uint32_t n)
{
	size_t size;
	uint8_t* blob = wwSceneFromRects(rects, n, &size);
	return openBlob(blob, size);
}

static inline UnitFixture openRoom(int32_t w, int32_t h)
{
	wwRect r = { 0, 0, w, h, 0, 128, 0 };
	return openFixture(&r, 1);
}

static inline void closeFixture(UnitFixture* f)
{
	wwDestroyContext(f->context);
	free(f->blob);
}

// Bench-sized unit: radius 0.5, 3 map units per second.
static inline wwUnitDef smallUnit(double x, double y)
{
	wwUnitDef d = wwDefaultUnitDef();
	d.position = wwMakeVec2(x, y);
	d.hardRadius = 0.5;
	d.softRadius = 0.75;
	d.maxSpeed = 3.0;
	d.acceleration = 10.0;
	d.deceleration = 12.0;
	d.height = 2.0;
	d.turnRate = 12.0;
	return d;
}

static inline wwUnitStateRecord unitState(UnitFixture* f, wwUnitId u)
{
	wwUnitStateRecord s;
	wwUnit_GetState(f->context, u, &s);
	return s;
}

static inline double distanceTo(UnitFixture* f, wwUnitId u, double x, double y)
{
	wwUnitStateRecord s = unitState(f, u);
	return sqrt((s.position.x - x) * (s.position.x - x) + (s.position.y - y) * (s.position.y - y));
}

static inline void stepN(UnitFixture* f, int n)
{
	for (int i = 0; i < n; ++i)
		wwWorld_Step(f->context, f->world);
}

// True when some collision record currently has this cooperation.
static inline bool hasCooperation(UnitFixture* f, wwCooperation coop)
{
	wwCollisionRecord r[256];
	uint32_t n = wwWorld_GetCollisions(f->context, f->world, r, 256);
	for (uint32_t i = 0; i < n; ++i)
	{
		if (r[i].cooperation == coop)
			return true;
	}
	return false;
}
