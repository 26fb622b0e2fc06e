// Levels and unit scenarios shared by the unit tests, the determinism check and the
// benchmarks (bench/bench_units.c writes them out for tests/bench/units.ts).
#pragma once

#include <stddef.h>
#include <stdint.h>

// An axis-aligned floor rectangle; rectangles that touch share portals, split at
// T-junctions. closed != 0 makes every portal of this rectangle blocking (a shut door).
typedef struct wwRect
{
	int32_t x0, y0, x1, y1;
	int32_t floor, ceiling;
	int32_t closed;
} wwRect;

// Compiled-level blob (malloc'd) with one sector per rectangle, in order.
uint8_t* wwSceneFromRects(const wwRect* rects, uint32_t count, size_t* size);

// Rectangles of the benchmark levels (malloc'd; *count set).
wwRect* wwRectsOpen(int32_t width, int32_t height, uint32_t* count); // one room 0..w x 0..h
wwRect* wwRectsPillars(uint32_t* count); // 120 x 120 with 41 2x2 pillars (quincunx)
wwRect* wwRectsTwoRoomsDoor(int32_t doorWidth, uint32_t* count); // rooms 0..120 and 124..244 (x), door at y 58..58+w

typedef enum wwScenarioKind
{
	WW_SCENARIO_CIRCLE = 0, // units on rings go to the opposite side
	WW_SCENARIO_CROWD = 1, // two crowds cross an open 120 x 120 area
	WW_SCENARIO_PILLARS = 2, // the same through 41 pillars
	WW_SCENARIO_STORM = 3, // 16 formations of 64 ordered on one tick; two cross a 4-unit door
	WW_SCENARIO_PATROL = 4, // the engine bench's crowd: a 64-unit grid of default units patrolling 48 north and back
} wwScenarioKind;

typedef struct wwScenario
{
	wwScenarioKind kind;
	wwRect* rects;
	uint32_t rectCount;
	uint32_t unitCount;
	double* start; // x, y per unit
	double* goal; // x, y per unit: the point (or final formation slot) it should reach
	int32_t* group; // group per unit (-1 none)
	uint32_t groupCount;
	double* groupGoal; // x, y per group (anchor goal)
	int32_t* doorGroup; // per group: 1 when it crosses the door
	double hardRadius, softRadius, maxSpeed, acceleration, deceleration, height;
	double turnRate; // radians per second
	double heading; // start heading, radians
	double spacing; // formation spacing
	int32_t patrol; // 1: each unit patrols start -> goal -> start (ping-pong) instead of moving to goal
	uint32_t ticks; // ticks the benchmark runs
} wwScenario;

void wwScenario_Make(wwScenario* s, wwScenarioKind kind, uint32_t units);
void wwScenario_Free(wwScenario* s);
