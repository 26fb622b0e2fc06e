// Unit scenes (see unit_scenes.h). Setup code, so libm is fine here: the wasm side
// reads the same numbers from the files bench_units writes.
#include "unit_scenes.h"
#include "scenes.h"

#define WW_SCENE_PI 3.14159265358979323846

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

static bool ww_Inside(const wwRect* r, double x, double y)
{
	return x > r->x0 && x < r->x1 && y > r->y0 && y < r->y1;
}

static int ww_CompareDouble(const void* a, const void* b)
{
	double x = *(const double*)a, y = *(const double*)b;
	return (x > y) - (x < y);
}

uint8_t* wwSceneFromRects(const wwRect* rects, uint32_t count, size_t* size)
{
	wwSceneBuilder b;
	wwScene_Init(&b);
	for (uint32_t i = 0; i < count; ++i)
	{
		const wwRect* r = rects + i;
		int32_t cx[4] = { r->x0, r->x1, r->x1, r->x0 }, cy[4] = { r->y0, r->y0, r->y1, r->y1 };
		int32_t* xy = NULL;
		int32_t* nb = NULL;
		uint32_t* fl = NULL;
		uint32_t n = 0, cap = 0;
		for (int side = 0; side < 4; ++side)
		{
			double ax = cx[side], ay = cy[side], bx = cx[(side + 1) % 4], by = cy[(side + 1) % 4];
			double len = fabs(bx - ax) + fabs(by - ay);
			double dx = (bx - ax) / len, dy = (by - ay) / len;
			// Split points: other rectangles' corners strictly inside this side.
			double* ts = malloc(sizeof(double) * (4 * count + 2));
			uint32_t tn = 0;
			ts[tn++] = 0.0;
			for (uint32_t j = 0; j < count; ++j)
			{
				if (j == i)
					continue;
				const wwRect* o = rects + j;
				int32_t ox[4] = { o->x0, o->x1, o->x1, o->x0 }, oy[4] = { o->y0, o->y0, o->y1, o->y1 };
				for (int k = 0; k < 4; ++k)
				{
					double t = (ox[k] - ax) * dx + (oy[k] - ay) * dy;
					double px = ax + dx * t, py = ay + dy * t;
					if (t > 0.0 && t < len && px == ox[k] && py == oy[k])
						ts[tn++] = t;
				}
			}
			qsort(ts, tn, sizeof(double), ww_CompareDouble);
			for (uint32_t k = 0; k < tn; ++k)
			{
				if (k > 0 && ts[k] == ts[k - 1])
					continue;
				double t1 = k + 1 < tn ? ts[k + 1] : len;
				for (uint32_t q = k + 1; q < tn && ts[q] == ts[k]; ++q)
					t1 = q + 1 < tn ? ts[q + 1] : len;
				double mid = 0.5 * (ts[k] + t1);
				// Outward normal of a counter-clockwise loop: (dy, -dx).
				double px = ax + dx * mid + dy * 0.25, py = ay + dy * mid - dx * 0.25;
				int32_t neighbor = -1;
				for (uint32_t j = 0; j < count && neighbor < 0; ++j)
				{
					if (j != i && ww_Inside(rects + j, px, py))
						neighbor = (int32_t)j;
				}
				if (n == cap)
				{
					cap = cap ? cap * 2 : 16;
					xy = realloc(xy, sizeof(int32_t) * 2 * cap);
					nb = realloc(nb, sizeof(int32_t) * cap);
					fl = realloc(fl, sizeof(uint32_t) * cap);
				}
				xy[2 * n] = (int32_t)(ax + dx * ts[k]);
				xy[2 * n + 1] = (int32_t)(ay + dy * ts[k]);
				nb[n] = neighbor;
				fl[n] = neighbor >= 0 && (r->closed || rects[neighbor].closed) ? 1u : 0u;
				n++;
			}
			free(ts);
		}
		wwScene_BeginSector(&b, r->floor, r->ceiling, 160);
		wwScene_AddLoop(&b, xy, n, nb, fl);
		free(xy);
		free(nb);
		free(fl);
	}
	uint8_t* blob = wwScene_Finish(&b, size);
	wwScene_Free(&b);
	return blob;
}

static wwRect ww_MakeRect(int32_t x0, int32_t y0, int32_t x1, int32_t y1)
{
	wwRect r = { x0, y0, x1, y1, 0, 128, 0 };
	return r;
}

wwRect* wwRectsOpen(int32_t width, int32_t height, uint32_t* count)
{
	wwRect* r = malloc(sizeof(wwRect));
	r[0] = ww_MakeRect(0, 0, width, height);
	*count = 1;
	return r;
}

// Pillar centres: a 5 x 5 lattice at 12 + 24 i and a 4 x 4 one at 24 + 24 i.
static bool ww_IsPillar(int32_t cx, int32_t cy)
{
	bool a = (cx - 12) % 24 == 0 && (cy - 12) % 24 == 0 && cx >= 12 && cx <= 108 && cy >= 12 && cy <= 108;
	bool b = cx % 24 == 0 && cy % 24 == 0 && cx >= 24 && cx <= 96 && cy >= 24 && cy <= 96;
	return a || b;
}

wwRect* wwRectsPillars(uint32_t* count)
{
	int32_t lines[24];
	uint32_t n = 0;
	lines[n++] = 0;
	for (int32_t c = 12; c <= 108; c += 12)
	{
		lines[n++] = c - 1;
		lines[n++] = c + 1;
	}
	lines[n++] = 120;
	wwRect* r = malloc(sizeof(wwRect) * n * n);
	uint32_t k = 0;
	for (uint32_t j = 0; j + 1 < n; ++j)
	{
		for (uint32_t i = 0; i + 1 < n; ++i)
		{
			int32_t x0 = lines[i], x1 = lines[i + 1], y0 = lines[j], y1 = lines[j + 1];
			if (x1 - x0 == 2 && y1 - y0 == 2 && ww_IsPillar(x0 + 1, y0 + 1))
				continue;
			r[k++] = ww_MakeRect(x0, y0, x1, y1);
		}
	}
	*count = k;
	return r;
}

wwRect* wwRectsTwoRoomsDoor(int32_t doorWidth, uint32_t* count)
{
	wwRect* r = malloc(sizeof(wwRect) * 3);
	r[0] = ww_MakeRect(0, 0, 120, 120);
	r[1] = ww_MakeRect(120, 58, 124, 58 + doorWidth);
	r[2] = ww_MakeRect(124, 0, 244, 120);
	*count = 3;
	return r;
}

static void ww_Alloc(wwScenario* s, uint32_t units, uint32_t groups)
{
	s->unitCount = units;
	s->start = calloc(2 * (size_t)units + 2, sizeof(double));
	s->goal = calloc(2 * (size_t)units + 2, sizeof(double));
	s->group = calloc((size_t)units + 1, sizeof(int32_t));
	for (uint32_t i = 0; i < units; ++i)
		s->group[i] = -1;
	s->groupCount = groups;
	s->groupGoal = calloc(2 * (size_t)groups + 2, sizeof(double));
	s->doorGroup = calloc((size_t)groups + 1, sizeof(int32_t));
}

// Rings of radius 10, 12.5, .. with 2-unit spacing along each ring.
static void ww_Circle(wwScenario* s, uint32_t units)
{
	ww_Alloc(s, units, 0);
	uint32_t placed = 0;
	double radius = 10.0;
	while (placed < units)
	{
		uint32_t ring = (uint32_t)(2.0 * WW_SCENE_PI * radius / 2.0);
		if (ring > units - placed)
			ring = units - placed;
		for (uint32_t k = 0; k < ring; ++k, ++placed)
		{
			double a = 2.0 * WW_SCENE_PI * k / ring + radius * 0.37;
			s->start[2 * placed] = radius * cos(a);
			s->start[2 * placed + 1] = radius * sin(a);
			s->goal[2 * placed] = -s->start[2 * placed];
			s->goal[2 * placed + 1] = -s->start[2 * placed + 1];
		}
		radius += 2.5;
	}
	int32_t half = (int32_t)ceil(radius + 8.0);
	// The room is centred on the origin.
	s->rects = malloc(sizeof(wwRect));
	s->rects[0] = ww_MakeRect(-half, -half, half, half);
	s->rectCount = 1;
}

// Two crowds on jittered lattices in the left and right bands; each goes to the mirror point.
static void ww_Crowd(wwScenario* s, uint32_t units, bool pillars)
{
	ww_Alloc(s, units, 0);
	s->rects = pillars ? wwRectsPillars(&s->rectCount) : wwRectsOpen(120, 120, &s->rectCount);
	wwRandom rng = { 0x5eed + units };
	uint32_t perSide = (units + 1) / 2;
	// Lattice spots in x 3..39, y 3..117 at 1.5 spacing, picked in a shuffled order.
	uint32_t cols = 24, rows = 76, spots = cols * rows;
	uint32_t* order = malloc(sizeof(uint32_t) * spots);
	for (uint32_t i = 0; i < spots; ++i)
		order[i] = i;
	for (uint32_t i = spots - 1; i > 0; --i)
	{
		uint32_t j = wwRandom_Next(&rng) % (i + 1);
		uint32_t t = order[i];
		order[i] = order[j];
		order[j] = t;
	}
	uint32_t next = 0;
	for (uint32_t u = 0; u < units; ++u)
	{
		if (u == perSide)
			next = 0; // the right crowd mirrors the left one's spots
		double x, y;
		for (;;)
		{
			uint32_t spot = order[next++ % spots];
			x = 3.0 + 1.5 * (spot % cols) + wwRandom_Range(&rng, -0.2, 0.2);
			y = 3.0 + 1.5 * (spot / cols) + wwRandom_Range(&rng, -0.2, 0.2);
			bool clear = true;
			for (int32_t cx = 12; pillars && cx <= 108; cx += 12)
				for (int32_t cy = 12; cy <= 108; cy += 12)
					if (ww_IsPillar(cx, cy) && fabs(x - cx) < 1.7 && fabs(y - cy) < 1.7)
						clear = false;
			if (clear)
				break;
		}
		bool right = u >= perSide;
		s->start[2 * u] = right ? 120.0 - x : x;
		s->start[2 * u + 1] = y;
		s->goal[2 * u] = right ? x : 120.0 - x;
		s->goal[2 * u + 1] = y;
	}
	free(order);
}

static void ww_BoxSlot(uint32_t i, uint32_t n, double spacing, double* ox, double* oy)
{
	uint32_t cols = 1;
	while (cols * cols < n)
		cols++;
	uint32_t rows = (n + cols - 1) / cols;
	uint32_t row = i / cols, col = i % cols;
	*ox = (0.5 * (rows - 1) - row) * spacing;
	*oy = (0.5 * (cols - 1) - col) * spacing;
}

static void ww_Storm(wwScenario* s)
{
	const uint32_t groups = 16, per = 64;
	ww_Alloc(s, groups * per, groups);
	s->rects = wwRectsTwoRoomsDoor(4, &s->rectCount);
	static const double centres[16][2] = { { 15, 15 }, { 15, 45 }, { 15, 75 }, { 15, 105 }, { 45, 15 }, { 45, 105 }, { 75, 15 },
		{ 75, 105 }, { 140, 15 }, { 140, 45 }, { 140, 75 }, { 140, 105 }, { 170, 15 }, { 170, 105 }, { 200, 15 }, { 200, 105 } };
	for (uint32_t g = 0; g < groups; ++g)
	{
		double cx = centres[g][0], cy = centres[g][1];
		double gx, gy;
		if (g == 1 || g == 2)
		{
			gx = 200.0; // the two door groups
			gy = g == 1 ? 45.0 : 75.0;
			s->doorGroup[g] = 1;
		}
		else if (g < 8)
		{
			gx = 120.0 - cx;
			gy = 120.0 - cy;
		}
		else
		{
			gx = 368.0 - cx;
			gy = 120.0 - cy;
		}
		s->groupGoal[2 * g] = gx;
		s->groupGoal[2 * g + 1] = gy;
		double facing = atan2(gy - cy, gx - cx);
		for (uint32_t i = 0; i < per; ++i)
		{
			uint32_t u = g * per + i;
			double ox, oy;
			ww_BoxSlot(i, per, s->spacing, &ox, &oy);
			// Start in formation facing +x; the goal slot faces the direction of travel.
			s->start[2 * u] = cx + ox;
			s->start[2 * u + 1] = cy + oy;
			s->goal[2 * u] = gx + cos(facing) * ox - sin(facing) * oy;
			s->goal[2 * u + 1] = gy + sin(facing) * ox + cos(facing) * oy;
			s->group[u] = (int32_t)g;
		}
	}
}

// tests/bench/engine.ts crowdLevel: one square room of side columns * 64 + 512, units on a
// 64-unit grid from (256, 256), each patrolling 48 north and back (ping-pong), facing north,
// with the level document's unit defaults (radius 16, speed 160, ..).
static void ww_Patrol(wwScenario* s, uint32_t units)
{
	ww_Alloc(s, units, 0);
	uint32_t columns = (uint32_t)ceil(sqrt((double)units));
	int32_t size = (int32_t)columns * 64 + 512;
	s->rects = wwRectsOpen(size, size, &s->rectCount);
	for (uint32_t i = 0; i < units; ++i)
	{
		double x = 256.0 + 64.0 * (i % columns), y = 256.0 + 64.0 * (i / columns);
		s->start[2 * i] = x;
		s->start[2 * i + 1] = y;
		s->goal[2 * i] = x;
		s->goal[2 * i + 1] = y + 48.0;
	}
	s->patrol = 1;
	s->hardRadius = 16.0;
	s->softRadius = 24.0;
	s->maxSpeed = 160.0;
	s->acceleration = 640.0;
	s->deceleration = 960.0;
	s->height = 56.0;
	s->turnRate = 2.0 * WW_SCENE_PI;
	s->heading = 90.0 * (WW_SCENE_PI / 180.0); // the engine's angle-in-degrees conversion, bit for bit
}

// Ticks for 1.3 times the longest straight start-goal way at top speed plus 3 s, rounded
// up to whole seconds (tests/bench/map12Crowd.ts does the same with path lengths).
static uint32_t ww_FairTicks(const wwScenario* s)
{
	double longest = 0.0;
	for (uint32_t i = 0; i < s->unitCount; ++i)
	{
		double d = hypot(s->goal[2 * i] - s->start[2 * i], s->goal[2 * i + 1] - s->start[2 * i + 1]);
		longest = d > longest ? d : longest;
	}
	return 60u * (uint32_t)ceil(1.3 * longest / s->maxSpeed + 3.0);
}

void wwScenario_Make(wwScenario* s, wwScenarioKind kind, uint32_t units)
{
	memset(s, 0, sizeof(*s));
	s->kind = kind;
	s->hardRadius = 0.5;
	s->softRadius = 0.75;
	s->maxSpeed = 3.0;
	s->acceleration = 10.0;
	s->deceleration = 12.0;
	s->height = 2.0;
	s->turnRate = 12.0;
	s->spacing = 1.5;
	switch (kind)
	{
		case WW_SCENARIO_CIRCLE:
			ww_Circle(s, units);
			s->ticks = units >= 4000 ? 300 : (units >= 1000 ? 900 : 1200);
			break;
		case WW_SCENARIO_CROWD:
		case WW_SCENARIO_PILLARS:
			ww_Crowd(s, units, kind == WW_SCENARIO_PILLARS);
			// 40 s covers the longest way (about 114 map units at 3 per second) of the smaller
			// crowds; the 1,000-unit ones take the MAP12 crossing's rule, 1.3 times the longest
			// way at top speed plus 3 s (53 s), so every unit could arrive unhindered (they ran
			// 25 s, in which more than half of them could not).
			s->ticks = units >= 1000 ? ww_FairTicks(s) : 2400;
			break;
		case WW_SCENARIO_STORM:
			ww_Storm(s);
			// 80 s: a door group's last unit has ~105 map units to the door at 3 per second,
			// then 64 units file through a door 4 units wide; 40 s could never clear it.
			s->ticks = 4800;
			break;
		case WW_SCENARIO_PATROL:
			ww_Patrol(s, units);
			s->ticks = 300; // 5 s, as `wrightwood sim --ticks 300` on the engine bench's level
			break;
	}
}

void wwScenario_Free(wwScenario* s)
{
	free(s->rects);
	free(s->start);
	free(s->goal);
	free(s->group);
	free(s->groupGoal);
	free(s->doorGroup);
	memset(s, 0, sizeof(*s));
}
