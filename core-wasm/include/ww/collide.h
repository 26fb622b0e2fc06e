// Wrightwood core: simple collision helpers (bounding spheres, AABBs, separating
// edge test for convex polygons with a per-pair cache). All lengths in map units.
#pragma once

#include "ww/base.h"
#include "ww/math.h"

/// A bounding sphere (a circle when z is ignored).
typedef struct wwSphere
{
	wwVec3 center; ///< map units
	double radius; ///< map units, >= 0
} wwSphere;

/// A 2D axis-aligned box; lower <= upper on both axes.
typedef struct wwAABB2
{
	wwVec2 lower, upper; ///< map units
} wwAABB2;

/// A 3D axis-aligned box; lower <= upper on all axes.
typedef struct wwAABB3
{
	wwVec3 lower, upper; ///< map units
} wwAABB3;

/// A convex polygon with counter-clockwise points (the caller owns the array).
typedef struct wwPolygon
{
	const wwVec2* points; ///< map units, counter-clockwise, convex
	int32_t count;        ///< >= 3
} wwPolygon;

/// Capacity of a wwSatCache (pairs remembered).
#define WW_SAT_CACHE_SIZE 64

/// One remembered pair: which polygon's edge last separated the pair.
typedef struct wwSatCacheEntry
{
	uint32_t keyA, keyB; ///< caller ids of the two polygons (keyA < keyB after ordering)
	int32_t owner;       ///< 0: edge of the polygon keyed keyA, 1: keyB, -1: empty slot
	int32_t edge;        ///< index of the separating edge in its polygon
} wwSatCacheEntry;

/// Caller-owned cache of separating edges, keyed by the pair of polygon ids.
/// Direct-mapped: a pair hashes to one slot; a colliding pair evicts it.
typedef struct wwSatCache
{
	wwSatCacheEntry entries[WW_SAT_CACHE_SIZE];
	uint64_t edgeTests; ///< edges tested against all points of the other polygon (cumulative)
	uint64_t hits;      ///< queries answered by the cached edge
} wwSatCache;

/// An empty cache with zero counters.
wwSatCache wwDefaultSatCache(void);

/// Spheres overlap (touching counts) when the center distance <= sum of radii.
bool wwSphere_Overlaps(wwSphere a, wwSphere b);

/// Point inside or on the sphere.
bool wwSphere_ContainsPoint(wwSphere s, wwVec3 p);

/// Point inside or on the box (closed intervals, as in the article's min/max test).
bool wwAABB2_ContainsPoint(wwAABB2 box, wwVec2 p);
bool wwAABB3_ContainsPoint(wwAABB3 box, wwVec3 p);

/// Boxes overlap (touching counts).
bool wwAABB2_Overlaps(wwAABB2 a, wwAABB2 b);
bool wwAABB3_Overlaps(wwAABB3 a, wwAABB3 b);

/// Separating-edge test: true when the convex polygons overlap (touching counts as
/// overlap), false when an edge of either polygon has the whole other polygon
/// strictly outside it. `cache` may be NULL; when given, the edge that separated the
/// pair (keyA, keyB) last time is tried first and the counters are updated.
bool wwPolygonsOverlap(const wwPolygon* a, uint32_t keyA, const wwPolygon* b, uint32_t keyB, wwSatCache* cache);
