// Wrightwood core: small 2D/3D vector math and exact integer predicates.
//
// Level coordinates are integers with |c| <= 2^20 map units, so differences fit in
// 22 bits and every cross/dot product of two differences fits in 44 bits: computed
// in double they are exact. Query points are doubles; predicates on them are exact
// whenever the query point has few enough mantissa bits (integers, dyadic fractions)
// and otherwise only wrong within ~1e-9 map units of the tested line.
#pragma once

#include <stdint.h>

/// A 2D point or vector in map units.
typedef struct wwVec2
{
	double x, y;
} wwVec2;

/// A 3D point or vector in map units (z up).
typedef struct wwVec3
{
	double x, y, z;
} wwVec3;

static inline wwVec2 wwMakeVec2(double x, double y)
{
	wwVec2 v = { x, y };
	return v;
}

static inline wwVec2 wwAdd2(wwVec2 a, wwVec2 b)
{
	return wwMakeVec2(a.x + b.x, a.y + b.y);
}

static inline wwVec2 wwSub2(wwVec2 a, wwVec2 b)
{
	return wwMakeVec2(a.x - b.x, a.y - b.y);
}

static inline wwVec2 wwScale2(double s, wwVec2 v)
{
	return wwMakeVec2(s * v.x, s * v.y);
}

static inline double wwDot2(wwVec2 a, wwVec2 b)
{
	return a.x * b.x + a.y * b.y;
}

/// z of the 3D cross product: positive when b is counter-clockwise from a.
static inline double wwCross2(wwVec2 a, wwVec2 b)
{
	return a.x * b.y - a.y * b.x;
}

/// Orientation of c relative to the directed line a->b: > 0 left (counter-clockwise),
/// < 0 right, 0 collinear. Exact for integer inputs within +-2^20.
static inline double wwOrient2(wwVec2 a, wwVec2 b, wwVec2 c)
{
	return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// Exact orientation for integer points (|coordinate| <= 2^30): -1, 0 or +1.
static inline int wwOrientInt(int32_t ax, int32_t ay, int32_t bx, int32_t by, int32_t cx, int32_t cy)
{
	int64_t d = ((int64_t)bx - ax) * ((int64_t)cy - ay) - ((int64_t)by - ay) * ((int64_t)cx - ax);
	return (d > 0) - (d < 0);
}

/// Nearest point to `point` on segment a-b (the dot-product ratio method of
/// "Crashing into the New Year", Game Developer 1999). A zero-length segment yields a.
wwVec2 wwNearestPointOnSegment(wwVec2 a, wwVec2 b, wwVec2 point);
