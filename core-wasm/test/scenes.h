// Hand-built and generated levels shared by tests, fuzz seeds and the benchmark.
// Every scene function returns a malloc'd compiled-level blob (free with free()).
#pragma once

#include <stddef.h>
#include <stdint.h>

typedef struct wwSceneBuilder
{
	int32_t* vertices; // x, y pairs
	uint32_t vertexCount, vertexCapacity;
	uint32_t* sectors; // floor, ceiling, light, firstLoop, loopCount, flags
	uint32_t sectorCount, sectorCapacity;
	uint32_t* loops; // firstEdge, edgeCount
	uint32_t loopCount, loopCapacity;
	uint32_t* edges; // vertex, neighbor, flags
	uint32_t edgeCount, edgeCapacity;
} wwSceneBuilder;

void wwScene_Init(wwSceneBuilder* b);
void wwScene_Free(wwSceneBuilder* b);
// Start a sector; subsequent loops belong to it. Returns its index.
int32_t wwScene_BeginSector(wwSceneBuilder* b, int32_t floor, int32_t ceiling, uint32_t light);
// Add a loop of n points (x, y pairs). neighbors/flags may be NULL (-1 / 0).
void wwScene_AddLoop(wwSceneBuilder* b, const int32_t* xy, uint32_t n, const int32_t* neighbors, const uint32_t* flags);
// Add an axis-aligned rectangle loop, counter-clockwise (or clockwise when cw != 0).
void wwScene_AddRect(wwSceneBuilder* b, int32_t x0, int32_t y0, int32_t x1, int32_t y1, int cw);
// Serialize to a blob (malloc'd).
uint8_t* wwScene_Finish(const wwSceneBuilder* b, size_t* size);

// Two 100x100 rooms side by side sharing a portal at x = 100 (sector 0 left, 1 right).
uint8_t* wwSceneTwoRooms(size_t* size);
// A concave "C" shape (sector 0) opening to +x, inside a big room (sector 1).
uint8_t* wwSceneConcaveC(size_t* size);
// Sector 0: a ring (outer square 0..400 + hole 100..300); sector 1: an island
// filling the hole, itself with a solid pillar hole 180..220.
uint8_t* wwSceneHoleIsland(size_t* size);
// Sector 0 made of two disjoint squares; sector 1 a separate square.
uint8_t* wwSceneMultiPolygon(size_t* size);
// Overlapping sectors: 0 big, 1 and 2 equal small squares overlapping each other
// inside 0 (tie -> 1), 3 a tiny square inside 1 and 2.
uint8_t* wwSceneOverlap(size_t* size);
// A star-like polygon whose vertices share x and y coordinates with each other,
// so rays and reference segments pass exactly through vertices.
uint8_t* wwSceneVertexFan(size_t* size);
// Synthetic large level: cols x rows irregular concave rooms on a jittered lattice,
// shared zig-zag sides as portals (some blocking), every 5th room with a pillar hole.
// 41 x 41 gives 1681 sectors and ~17000 edges over ~7800 x 7800 map units.
uint8_t* wwSceneSynthetic(int32_t cols, int32_t rows, size_t* size);

// Deterministic random numbers for tests and benchmarks.
typedef struct wwRandom
{
	uint64_t state;
} wwRandom;
uint32_t wwRandom_Next(wwRandom* r);
// Uniform in [lo, hi)
double wwRandom_Range(wwRandom* r, double lo, double hi);

// Edges of a valid blob as segments (malloc'd), for brute-force checks in tests.
typedef struct wwSceneSegment
{
	int32_t ax, ay, bx, by;
	int32_t sector, neighbor;
	uint32_t flags;
} wwSceneSegment;
wwSceneSegment* wwScene_ReadSegments(const uint8_t* blob, uint32_t* count);
