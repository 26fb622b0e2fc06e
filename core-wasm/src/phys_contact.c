// Contacts: shape points against the floor plane, capsule against capsule between
// bodies of different groups, and the hit records made from them.
//
// Floor points (a capsule's two segment ends, a box's corners) keep their impulses from
// tick to tick. Body-body contacts are found once per tick (closest points of the two
// segments, a speculative margin grown by the approach speed) and solved every substep
// with the separation measured from the bodies' current poses, as Box2D v3 does with
// its manifolds. Their impulses start at zero each tick, so each tick's summed impulse
// is exactly what that tick's substeps applied.
#include "phys_core.h"

#define WW_SPECULATIVE 0.02 // m: contacts start this far before touching (Box2D: 4 linear slops)

// ---- floor ----

// Once per tick: which floor points are in contact (within the speculative margin); the
// others drop their impulses.
static void ww_MarkFloorPoints(wwPhysWorld* w, wwPhysBody* b)
{
	double dt = w->def.timeStep;
	if (!b->floorContact || b->invMass == 0.0)
		return;
	// A body whose every point is higher above the floor than the margin its fastest
	// downward speed can make (a bound: no point is farther than floorReach from the
	// centre nor falls faster than -v.z + |w| floorReach) has none in contact: the same
	// answer as measuring each point, without turning them (a hand, the chest, a raised
	// sword). The 1e-9 m covers the rounding of the exact test.
	double fall = -b->v.z + ww_Length3(b->w) * b->floorReach;
	double most = WW_SPECULATIVE + (fall > 0.0 ? fall * dt : 0.0);
	bool clear = b->p.z - b->floorHeight - b->floorReach > most + 1e-9;
	for (int32_t k = 0; clear && k < b->floorPointCount; ++k)
	{
		b->floorActive[k] = false;
		b->floorNormal[k] = b->floorTangentX[k] = b->floorTangentY[k] = 0.0;
	}
	for (int32_t k = 0; !clear && k < b->floorPointCount; ++k)
	{
		wwVec3 r = wwQuatRotate(b->q, b->floorLocal[k]);
		double s = b->p.z + r.z - b->floorRadius[k] - b->floorHeight;
		double vz = ww_PointVelocity(b, r).z;
		double margin = WW_SPECULATIVE + (vz < 0.0 ? -vz * dt : 0.0);
		b->floorActive[k] = s < margin;
		if (!b->floorActive[k])
			b->floorNormal[k] = b->floorTangentX[k] = b->floorTangentY[k] = 0.0;
	}
}

// This tick's floor rows, a character's (or a lone body's) together: its bodies' first
// points in contact, then their second ones, and so on. A row reads and writes only its
// body, so the solve's numbers are those of body order, while rows in a row on different
// bodies (the two feet) are chains of arithmetic the processor overlaps.
void ww_RefreshFloorPoints(wwPhysWorld* w)
{
	w->floorRowCount = 0;
	for (int32_t b0 = 0; b0 < w->bodyCount;)
	{
		const wwPhysBody* first = w->bodies + b0;
		bool character = first->character >= 0 && w->characters[first->character].firstBody == b0;
		int32_t b1 = character ? b0 + WW_CHARACTER_BODY_COUNT : b0 + 1;
		int32_t next[WW_CHARACTER_BODY_COUNT]; // per body, the next point to list
		for (int32_t i = b0; i < b1; ++i)
		{
			ww_MarkFloorPoints(w, w->bodies + i);
			w->floorRowStart[i] = w->floorRowCount;
			next[i - b0] = 0;
		}
		for (bool listed = true; listed;)
		{
			listed = false;
			for (int32_t i = b0; i < b1; ++i)
			{
				const wwPhysBody* b = w->bodies + i;
				int32_t* k = next + (i - b0);
				while (*k < b->floorPointCount && !b->floorActive[*k])
					++*k;
				if (*k == b->floorPointCount)
					continue;
				wwFloorRow* row = w->floorRows + w->floorRowCount++;
				row->body = i;
				row->point = (*k)++;
				listed = true;
			}
		}
		b0 = b1;
	}
	w->floorRowStart[w->bodyCount] = w->floorRowCount;
}

// The rows' arms and effective masses for the bodies' current poses (the substep's
// start, then again after the positions moved); `movedOnly`: only the rows of bodies the
// projection moved, the others are where the move left them.
void ww_PrepareFloor(wwPhysWorld* w, const wwIsland* island, bool movedOnly)
{
	for (int32_t i = island->floor0; i < island->floor1; ++i)
	{
		wwFloorRow* row = w->floorRows + i;
		const wwPhysBody* b = w->bodies + row->body;
		if (movedOnly && b->movedAt <= 1)
			continue;
		wwVec3 r = wwQuatRotate(b->q, b->floorLocal[row->point]);
		r.z -= b->floorRadius[row->point];
		row->r = r;
		// The arm's cross products with z, x and y: (r.y, -r.x, 0), (0, r.z, -r.y) and
		// (-r.z, 0, r.x), each one's zero left out of its products (the same sums).
		const double* m = b->invIw.m;
		double nx = r.y, ny = -r.x, xy = r.z, xz = -r.y, yx = -r.z, yz = r.x;
		row->spinN = ww_V3(m[0] * nx + m[1] * ny, m[3] * nx + m[4] * ny, m[6] * nx + m[7] * ny);
		row->spinX = ww_V3(m[1] * xy + m[2] * xz, m[4] * xy + m[5] * xz, m[7] * xy + m[8] * xz);
		row->spinY = ww_V3(m[0] * yx + m[2] * yz, m[3] * yx + m[5] * yz, m[6] * yx + m[8] * yz);
		row->normalMass = 1.0 / (b->invMass + (nx * row->spinN.x + ny * row->spinN.y));
		row->tangentXMass = 1.0 / (b->invMass + (xy * row->spinX.y + xz * row->spinX.z));
		row->tangentYMass = 1.0 / (b->invMass + (yx * row->spinY.x + yz * row->spinY.z));
	}
}

// A row's body velocities are kept in locals through its normal and friction updates
// and written back once (as the joint solve does, phys_joint.c: the same arithmetic
// without the round trips through memory), and so are its impulses.
static void ww_SolveFloor(wwPhysWorld* w, const wwIsland* island, bool useBias)
{
	for (int32_t i = island->floor0; i < island->floor1; ++i)
	{
		const wwFloorRow* row = w->floorRows + i;
		wwPhysBody* b = w->bodies + row->body;
		int32_t k = row->point;
		wwVec3 r = row->r, bv = b->v, bw = b->w;
		double invMass = b->invMass, normal = b->floorNormal[k], tx = b->floorTangentX[k], ty = b->floorTangentY[k];
		// Non-penetration.
		double s = b->p.z + r.z - b->floorHeight;
		wwSoft soft = ww_OneSidedRow(&w->contactSoft, s, w->invH, useBias, w->def.contactPushSpeed);
		double vn = ww_Add3(bv, ww_Cross3(bw, r)).z;
		double impulse = -(soft.massScale * row->normalMass) * (vn + soft.biasRate) - soft.impulseScale * normal;
		double next = normal + impulse;
		if (next < 0.0)
			next = 0.0;
		double dn = next - normal;
		bv.z += invMass * dn;
		bw = ww_MulAdd3(bw, dn, row->spinN);
		// Friction: both tangents, then the pair clamped to the Coulomb disc.
		wwVec3 v = ww_Add3(bv, ww_Cross3(bw, r));
		double fx = tx - v.x * row->tangentXMass, fy = ty - v.y * row->tangentYMass;
		double most = b->friction * next, len2 = fx * fx + fy * fy;
		if (len2 > most * most)
		{
			double scale = most / sqrt(len2);
			fx *= scale;
			fy *= scale;
		}
		double dx = fx - tx, dy = fy - ty;
		bv.x += invMass * dx;
		bv.y += invMass * dy;
		b->v = bv;
		b->w = ww_MulAdd3(ww_MulAdd3(bw, dx, row->spinX), dy, row->spinY);
		b->floorNormal[k] = next;
		b->floorTangentX[k] = fx;
		b->floorTangentY[k] = fy;
	}
}

// ---- capsule proxies and closest points ----

typedef struct wwSegment
{
	wwVec3 a, b; // world ends
	double radius;
} wwSegment;

// The capsule a body collides with other bodies as: its own, or for a box one along the
// box's longest axis with the mean of the other two half sizes as radius.
static void ww_ProxyLocal(const wwPhysBody* b, wwVec3* p0, wwVec3* p1, double* radius)
{
	if (b->shape.type == WW_SHAPE_CAPSULE)
	{
		wwVec3 o = b->shape.offset;
		*p0 = ww_V3(o.x, o.y, o.z - b->shape.halfLength);
		*p1 = ww_V3(o.x, o.y, o.z + b->shape.halfLength);
		*radius = b->shape.radius;
		return;
	}
	wwVec3 o = b->shape.offset;
	wwVec3 e = b->shape.halfExtents;
	double ex[3] = { e.x, e.y, e.z };
	int axis = ex[0] >= ex[1] && ex[0] >= ex[2] ? 0 : (ex[1] >= ex[2] ? 1 : 2);
	double r = 0.5 * (ex[(axis + 1) % 3] + ex[(axis + 2) % 3]);
	double hl = ex[axis] > r ? ex[axis] - r : 0.0;
	double d[3] = { 0, 0, 0 };
	d[axis] = hl;
	*p0 = ww_V3(o.x - d[0], o.y - d[1], o.z - d[2]);
	*p1 = ww_V3(o.x + d[0], o.y + d[1], o.z + d[2]);
	*radius = r;
}

static wwSegment ww_Proxy(const wwPhysBody* b)
{
	wwVec3 p0, p1;
	wwSegment s;
	ww_ProxyLocal(b, &p0, &p1, &s.radius);
	s.a = ww_Add3(b->p, wwQuatRotate(b->q, p0));
	s.b = ww_Add3(b->p, wwQuatRotate(b->q, p1));
	return s;
}

// Closest points of segments p1-q1 and p2-q2 (parameters s, t in [0, 1]).
static void ww_ClosestSegments(wwVec3 p1, wwVec3 q1, wwVec3 p2, wwVec3 q2, double* sOut, double* tOut)
{
	wwVec3 d1 = ww_Sub3(q1, p1), d2 = ww_Sub3(q2, p2), r = ww_Sub3(p1, p2);
	double a = ww_Dot3(d1, d1), e = ww_Dot3(d2, d2), f = ww_Dot3(d2, r);
	double s = 0.0, t = 0.0;
	const double eps = 1e-12;
	if (a <= eps && e <= eps)
		;
	else if (a <= eps)
		t = ww_ClampD(f / e, 0.0, 1.0);
	else
	{
		double c = ww_Dot3(d1, r);
		if (e <= eps)
			s = ww_ClampD(-c / a, 0.0, 1.0);
		else
		{
			double b = ww_Dot3(d1, d2), denom = a * e - b * b;
			s = denom > eps * a * e ? ww_ClampD((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
			t = (b * s + f) / e;
			if (t < 0.0)
			{
				t = 0.0;
				s = ww_ClampD(-c / a, 0.0, 1.0);
			}
			else if (t > 1.0)
			{
				t = 1.0;
				s = ww_ClampD((b - c) / a, 0.0, 1.0);
			}
		}
	}
	*sOut = s;
	*tOut = t;
}

static wwVec3 ww_Lerp3(wwVec3 a, wwVec3 b, double t)
{
	return ww_Add3(a, ww_Scale3(t, ww_Sub3(b, a)));
}

// Two unit tangents perpendicular to n.
static void ww_Tangents(wwVec3 n, wwVec3* t1, wwVec3* t2)
{
	wwVec3 ref = fabs(n.x) < 0.57 ? ww_V3(1, 0, 0) : ww_V3(0, 1, 0);
	*t1 = ww_Normalize3(ww_Cross3(n, ref));
	*t2 = ww_Cross3(n, *t1);
}

// Shapes ia and ib; the bodies that move them are their parents when attached.
static void ww_TryPair(wwPhysWorld* w, int32_t ia, int32_t ib)
{
	const wwPhysBody* shapeA = w->bodies + ia;
	const wwPhysBody* shapeB = w->bodies + ib;
	if (shapeA->group != 0 && shapeA->group == shapeB->group)
		return;
	int32_t da = shapeA->parent >= 0 ? shapeA->parent : ia, db = shapeB->parent >= 0 ? shapeB->parent : ib;
	wwPhysBody* a = w->bodies + da;
	wwPhysBody* b = w->bodies + db;
	if (da == db || (a->invMass == 0.0 && b->invMass == 0.0))
		return;
	wwSegment sa = ww_Proxy(shapeA), sb = ww_Proxy(shapeB);
	double s, t;
	ww_ClosestSegments(sa.a, sa.b, sb.a, sb.b, &s, &t);
	wwVec3 ca = ww_Lerp3(sa.a, sa.b, s), cb = ww_Lerp3(sb.a, sb.b, t);
	wwVec3 d = ww_Sub3(cb, ca);
	double dist = ww_Length3(d);
	double gap = dist - sa.radius - sb.radius;
	wwVec3 n = dist > 1e-9 ? ww_Scale3(1.0 / dist, d) : ww_V3(0, 0, 1);
	wwVec3 rA = ww_Sub3(ww_MulAdd3(ca, sa.radius, n), a->p), rB = ww_Sub3(ww_MulAdd3(cb, -sb.radius, n), b->p);
	wwVec3 dv = ww_Sub3(ww_PointVelocity(b, rB), ww_PointVelocity(a, rA));
	double approach = -ww_Dot3(dv, n);
	double margin = WW_SPECULATIVE + (approach > 0.0 ? approach * w->def.timeStep : 0.0);
	if (gap >= margin || w->contactCount >= w->def.contactCapacity)
		return;
	wwPhysContact* c = w->contacts + w->contactCount++;
	memset(c, 0, sizeof(*c));
	c->a = da;
	c->b = db;
	c->shapeA = ia;
	c->shapeB = ib;
	c->localA = wwQuatRotate(wwQuatConj(a->q), ww_Sub3(ca, a->p));
	c->localB = wwQuatRotate(wwQuatConj(b->q), ww_Sub3(cb, b->p));
	c->radiusA = sa.radius;
	c->radiusB = sb.radius;
	c->normal = n;
	ww_Tangents(n, &c->t1, &c->t2);
	c->friction = sqrt(a->friction * b->friction);
	c->point = ww_Scale3(0.5, ww_Add3(ww_MulAdd3(ca, sa.radius, n), ww_MulAdd3(cb, -sb.radius, n)));
	c->approachSpeed = approach;
	c->relativeSpeed = ww_Length3(dv);
}

// Each body's bounding sphere for the tick: its proxy's, with the fastest speed of any of
// its points (centre of mass speed plus spin times the farthest reach from it).
static void ww_BodyBounds(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->bodyCount; ++i)
	{
		const wwPhysBody* b = w->bodies + i;
		wwSegment s = ww_Proxy(b);
		wwBodyBound* bound = w->bounds + i;
		bound->centre = ww_Scale3(0.5, ww_Add3(s.a, s.b));
		bound->radius = 0.5 * ww_Length3(ww_Sub3(s.b, s.a)) + s.radius;
		bound->speed = ww_Length3(b->v) + ww_Length3(b->w) * (ww_Length3(ww_Sub3(bound->centre, b->p)) + bound->radius);
	}
}

// Whether two bodies' spheres can come within the speculative margin this tick.
static bool ww_BoundsMeet(const wwPhysWorld* w, int32_t a, int32_t b)
{
	const wwBodyBound* ba = w->bounds + a;
	const wwBodyBound* bb = w->bounds + b;
	wwVec3 d = ww_Sub3(bb->centre, ba->centre);
	double reach = ba->radius + bb->radius + (ba->speed + bb->speed) * w->def.timeStep + 2.0 * WW_SPECULATIVE;
	return ww_Dot3(d, d) <= reach * reach;
}

// Jointed bodies do not collide with each other (Box2D's collideConnected false).
static bool ww_Jointed(const wwPhysWorld* w, int32_t a, int32_t b)
{
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		const wwPhysJoint* j = w->joints + i;
		if ((j->a == a && j->b == b) || (j->a == b && j->b == a))
			return true;
	}
	return false;
}

// Characters are tested as whole clusters first (their bounding spheres, grown by how
// far they can move in a tick), then body by body, each pair's spheres before their
// shapes. Bodies of no character are tested against every body.
void ww_FindContacts(wwPhysWorld* w)
{
	w->contactCount = 0;
	double dt = w->def.timeStep;
	int32_t nc = w->characterCount;
	bool bounds = false;
	for (int32_t ci = 0; ci < nc; ++ci)
	{
		const wwPhysCharacter* A = w->characters + ci;
		for (int32_t cj = ci + 1; cj < nc; ++cj)
		{
			const wwPhysCharacter* B = w->characters + cj;
			if (A->def.group != 0 && A->def.group == B->def.group)
				continue;
			wwVec3 d = ww_Sub3(B->boundCentre, A->boundCentre);
			double reach = A->boundRadius + B->boundRadius + (A->boundSpeed + B->boundSpeed) * dt + 2.0 * WW_SPECULATIVE;
			if (ww_Dot3(d, d) > reach * reach)
				continue;
			if (!bounds)
				ww_BodyBounds(w);
			bounds = true;
			for (int32_t i = 0; i < WW_CHARACTER_BODY_COUNT; ++i)
				for (int32_t k = 0; k < WW_CHARACTER_BODY_COUNT; ++k)
					if (ww_BoundsMeet(w, A->firstBody + i, B->firstBody + k))
						ww_TryPair(w, A->firstBody + i, B->firstBody + k);
		}
	}
	for (int32_t i = 0; i < w->bodyCount; ++i)
	{
		if (w->bodies[i].character >= 0)
			continue;
		if (!bounds)
			ww_BodyBounds(w);
		bounds = true;
		for (int32_t k = 0; k < w->bodyCount; ++k)
		{
			if (k == i || (w->bodies[k].character < 0 && k < i))
				continue;
			if (ww_BoundsMeet(w, i, k) && !ww_Jointed(w, i, k))
				ww_TryPair(w, i < k ? i : k, i < k ? k : i);
		}
	}
}

// ---- body-body solve ----

typedef struct wwContactArms
{
	wwVec3 rA, rB;
	double separation;
} wwContactArms;

static wwContactArms ww_Arms(const wwPhysWorld* w, const wwPhysContact* c)
{
	const wwPhysBody* a = w->bodies + c->a;
	const wwPhysBody* b = w->bodies + c->b;
	wwVec3 ca = ww_Add3(a->p, wwQuatRotate(a->q, c->localA)), cb = ww_Add3(b->p, wwQuatRotate(b->q, c->localB));
	wwVec3 sa = ww_MulAdd3(ca, c->radiusA, c->normal), sb = ww_MulAdd3(cb, -c->radiusB, c->normal);
	wwVec3 mid = ww_Scale3(0.5, ww_Add3(sa, sb));
	wwContactArms arms = { ww_Sub3(mid, a->p), ww_Sub3(mid, b->p), ww_Dot3(ww_Sub3(sb, sa), c->normal) };
	return arms;
}

static void ww_ApplyPair(wwPhysBody* a, wwPhysBody* b, wwVec3 impulse, const wwContactArms* arms)
{
	ww_ApplyImpulse(a, ww_Scale3(-1.0, impulse), arms->rA);
	ww_ApplyImpulse(b, impulse, arms->rB);
}

void ww_WarmStartContacts(wwPhysWorld* w, const wwIsland* island)
{
	for (int32_t i = island->floor0; i < island->floor1; ++i)
	{
		const wwFloorRow* row = w->floorRows + i;
		wwPhysBody* b = w->bodies + row->body;
		int32_t k = row->point;
		b->v = ww_MulAdd3(b->v, b->invMass, ww_V3(b->floorTangentX[k], b->floorTangentY[k], b->floorNormal[k]));
		b->w = ww_MulAdd3(ww_MulAdd3(ww_MulAdd3(b->w, b->floorNormal[k], row->spinN), b->floorTangentX[k], row->spinX),
			b->floorTangentY[k], row->spinY);
	}
	if (!island->contacts)
		return;
	for (int32_t i = 0; i < w->contactCount; ++i)
	{
		wwPhysContact* c = w->contacts + i;
		wwContactArms arms = ww_Arms(w, c);
		wwVec3 p = ww_Add3(ww_Scale3(c->normalImpulse, c->normal),
			ww_Add3(ww_Scale3(c->tangentImpulse1, c->t1), ww_Scale3(c->tangentImpulse2, c->t2)));
		ww_ApplyPair(w->bodies + c->a, w->bodies + c->b, p, &arms);
	}
}

void ww_SolveContacts(wwPhysWorld* w, const wwIsland* island, bool useBias)
{
	ww_SolveFloor(w, island, useBias);
	if (!island->contacts)
		return;
	for (int32_t i = 0; i < w->contactCount; ++i)
	{
		wwPhysContact* c = w->contacts + i;
		wwPhysBody* a = w->bodies + c->a;
		wwPhysBody* b = w->bodies + c->b;
		wwContactArms arms = ww_Arms(w, c);
		double s = arms.separation;
		wwSoft row = ww_OneSidedRow(&w->contactSoft, s, w->invH, useBias, w->def.contactPushSpeed);
		double bias = row.biasRate, massScale = row.massScale, impulseScale = row.impulseScale;
		wwVec3 dv = ww_Sub3(ww_PointVelocity(b, arms.rB), ww_PointVelocity(a, arms.rA));
		double mn = ww_PointMass(a, b, arms.rA, arms.rB, c->normal);
		double impulse = -mn * massScale * (ww_Dot3(dv, c->normal) + bias) - impulseScale * c->normalImpulse;
		double next = c->normalImpulse + impulse;
		if (next < 0.0)
			next = 0.0;
		ww_ApplyPair(a, b, ww_Scale3(next - c->normalImpulse, c->normal), &arms);
		c->normalImpulse = next;
		dv = ww_Sub3(ww_PointVelocity(b, arms.rB), ww_PointVelocity(a, arms.rA));
		double f1 = c->tangentImpulse1 - ww_PointMass(a, b, arms.rA, arms.rB, c->t1) * ww_Dot3(dv, c->t1);
		double f2 = c->tangentImpulse2 - ww_PointMass(a, b, arms.rA, arms.rB, c->t2) * ww_Dot3(dv, c->t2);
		double most = c->friction * next, len = sqrt(f1 * f1 + f2 * f2);
		if (len > most)
		{
			f1 *= most / len;
			f2 *= most / len;
		}
		wwVec3 ft = ww_Add3(ww_Scale3(f1 - c->tangentImpulse1, c->t1), ww_Scale3(f2 - c->tangentImpulse2, c->t2));
		ww_ApplyPair(a, b, ft, &arms);
		c->tangentImpulse1 = f1;
		c->tangentImpulse2 = f2;
	}
}

// What this substep applied (its accumulated impulses) joins the tick's sum.
void ww_FinishContactsSubstep(wwPhysWorld* w)
{
	for (int32_t i = 0; i < w->contactCount; ++i)
	{
		wwPhysContact* c = w->contacts + i;
		wwVec3 p = ww_Add3(ww_Scale3(c->normalImpulse, c->normal),
			ww_Add3(ww_Scale3(c->tangentImpulse1, c->t1), ww_Scale3(c->tangentImpulse2, c->t2)));
		c->impulseSum = ww_Add3(c->impulseSum, p);
	}
}

// ---- reports and hits ----

void ww_ReportContacts(wwPhysWorld* w)
{
	w->reportCount = 0;
	w->hitCount = 0;
	for (int32_t i = 0; i < w->contactCount; ++i)
	{
		const wwPhysContact* c = w->contacts + i;
		if (c->impulseSum.x == 0.0 && c->impulseSum.y == 0.0 && c->impulseSum.z == 0.0)
			continue;
		wwBodyContact* r = w->reports + w->reportCount++;
		r->bodyA = c->shapeA;
		r->bodyB = c->shapeB;
		r->point = c->point;
		r->normal = c->normal;
		r->approachSpeed = c->approachSpeed;
		r->relativeSpeed = c->relativeSpeed;
		r->impulse = c->impulseSum;
		const wwPhysBody* a = w->bodies + c->shapeA;
		const wwPhysBody* b = w->bodies + c->shapeB;
		if (a->character < 0 || b->character < 0 || a->character == b->character || w->hitCount >= w->def.hitCapacity)
			continue;
		bool swordA = a->part == WW_CHAR_SWORD, swordB = b->part == WW_CHAR_SWORD;
		if (!swordA && !swordB)
			continue;
		wwCharacterHit* hit = w->hits + w->hitCount++;
		// The sword is the attacker's; sword on sword is a block, A's sword the attacker.
		bool attackerIsA = swordA;
		hit->attacker = attackerIsA ? a->character : b->character;
		hit->victim = attackerIsA ? b->character : a->character;
		hit->part = (wwCharacterPart)(attackerIsA ? b->part : a->part);
		hit->point = c->point;
		hit->relativeSpeed = c->relativeSpeed;
		hit->impulse = attackerIsA ? c->impulseSum : ww_Scale3(-1.0, c->impulseSum);
	}
}

const wwBodyContact* wwPhysWorld_GetContacts(const wwPhysWorld* w, int32_t* count)
{
	if (count)
		*count = w ? w->reportCount : 0;
	return w ? w->reports : NULL;
}

const wwCharacterHit* wwPhysWorld_GetHits(const wwPhysWorld* w, int32_t* count)
{
	if (count)
		*count = w ? w->hitCount : 0;
	return w ? w->hits : NULL;
}
