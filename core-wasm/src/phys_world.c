// Physics world: bodies, the substepped soft step, the state hash and snapshots.
//
// The step follows Box2D v3's soft step (solver.c, "Solver2D"): per substep,
// integrate velocities, warm start, solve with the soft position bias, integrate
// positions, relax without the bias. Restitution is off, so there is no restitution pass.
#include "phys_core.h"

// ---- quaternions and 3x3 matrices ----

#undef wwQuatMul
#undef wwQuatConj
#undef wwQuatRotate
#undef wwQuatNormalize

wwQuat wwQuatMul(wwQuat a, wwQuat b)
{
	return ww_QMul(a, b);
}

wwQuat wwQuatConj(wwQuat q)
{
	return ww_QConj(q);
}

wwQuat wwQuatNormalize(wwQuat q)
{
	return ww_QNormalize(q);
}

wwVec3 wwQuatRotate(wwQuat q, wwVec3 v)
{
	return ww_QRotate(q, v);
}

#define wwQuatMul ww_QMul
#define wwQuatConj ww_QConj
#define wwQuatRotate ww_QRotate
#define wwQuatNormalize ww_QNormalize

wwQuat wwQuatFromAxisAngle(wwVec3 axis, double angle)
{
	double s = wwSin(0.5 * angle), c = wwCos(0.5 * angle);
	wwQuat q = { axis.x * s, axis.y * s, axis.z * s, c };
	return q;
}

wwVec3 wwQuatToRotationVector(wwQuat q)
{
	if (q.w < 0.0)
		q = (wwQuat){ -q.x, -q.y, -q.z, -q.w };
	wwVec3 u = { q.x, q.y, q.z };
	double s = ww_Length3(u);
	if (s < 1e-9)
		return ww_Scale3(2.0, u); // the series' first term: exact to 1e-27 rad
	return ww_Scale3(2.0 * wwAtan2(s, q.w) / s, u);
}

wwQuat wwQuatFromBasis(wwVec3 x, wwVec3 y, wwVec3 z)
{
	// Shepperd's method: pick the largest of w, x, y, z to divide by.
	double m00 = x.x, m11 = y.y, m22 = z.z;
	double trace = m00 + m11 + m22;
	wwQuat q;
	if (trace > 0.0)
	{
		double s = 2.0 * sqrt(1.0 + trace);
		q = (wwQuat){ (y.z - z.y) / s, (z.x - x.z) / s, (x.y - y.x) / s, 0.25 * s };
	}
	else if (m00 > m11 && m00 > m22)
	{
		double s = 2.0 * sqrt(1.0 + m00 - m11 - m22);
		q = (wwQuat){ 0.25 * s, (y.x + x.y) / s, (z.x + x.z) / s, (y.z - z.y) / s };
	}
	else if (m11 > m22)
	{
		double s = 2.0 * sqrt(1.0 + m11 - m00 - m22);
		q = (wwQuat){ (y.x + x.y) / s, 0.25 * s, (z.y + y.z) / s, (z.x - x.z) / s };
	}
	else
	{
		double s = 2.0 * sqrt(1.0 + m22 - m00 - m11);
		q = (wwQuat){ (z.x + x.z) / s, (z.y + y.z) / s, 0.25 * s, (x.y - y.x) / s };
	}
	return wwQuatNormalize(q);
}

// Reads the upper triangle only and writes a symmetric result (the callers' matrices are
// symmetric; mirroring keeps them exactly so).
wwMat3 ww_Mat3InverseSym(const wwMat3* a)
{
	const double* m = a->m;
	double c00 = m[4] * m[8] - m[5] * m[5];
	double c01 = m[5] * m[2] - m[1] * m[8];
	double c02 = m[1] * m[5] - m[4] * m[2];
	double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
	wwMat3 r;
	if (!(fabs(det) > 1e-300))
	{
		memset(&r, 0, sizeof(r));
		return r;
	}
	double d = 1.0 / det;
	double r00 = c00 * d, r01 = c01 * d, r02 = c02 * d;
	double r11 = (m[0] * m[8] - m[2] * m[2]) * d;
	double r12 = (m[2] * m[1] - m[0] * m[5]) * d;
	double r22 = (m[0] * m[4] - m[1] * m[1]) * d;
	r = (wwMat3){ { r00, r01, r02, r01, r11, r12, r02, r12, r22 } };
	return r;
}

wwMat3 ww_RotateDiag(wwQuat q, wwVec3 d)
{
	// Columns of R are the rotated axes; (R D R^T)_ij = sum_k R_ik d_k R_jk, the upper
	// triangle computed and mirrored (exactly symmetric).
	wwVec3 c0 = ww_QAxisX(q), c1 = ww_QAxisY(q), c2 = ww_QAxisZ(q);
	wwVec3 e0 = ww_V3(c0.x * d.x, c1.x * d.y, c2.x * d.z), e1 = ww_V3(c0.y * d.x, c1.y * d.y, c2.y * d.z);
	wwVec3 e2 = ww_V3(c0.z * d.x, c1.z * d.y, c2.z * d.z);
	wwVec3 r0 = ww_V3(c0.x, c1.x, c2.x), r1 = ww_V3(c0.y, c1.y, c2.y), r2 = ww_V3(c0.z, c1.z, c2.z);
	double m00 = ww_Dot3(e0, r0), m01 = ww_Dot3(e0, r1), m02 = ww_Dot3(e0, r2);
	double m11 = ww_Dot3(e1, r1), m12 = ww_Dot3(e1, r2), m22 = ww_Dot3(e2, r2);
	wwMat3 m = { { m00, m01, m02, m01, m11, m12, m02, m12, m22 } };
	return m;
}

wwSoft ww_MakeSoft(double hertz, double dampingRatio, double h)
{
	if (hertz <= 0.0)
		return (wwSoft){ 0.0, 1.0, 0.0 };
	double omega = 2.0 * 3.14159265358979323846 * hertz;
	double a1 = 2.0 * dampingRatio + h * omega;
	double a2 = h * omega * a1;
	double a3 = 1.0 / (1.0 + a2);
	return (wwSoft){ omega / a1, a2 * a3, a3 };
}

// ---- definitions ----

wwBodyDef wwDefaultBodyDef(void)
{
	wwBodyDef def;
	memset(&def, 0, sizeof(def));
	def.rotation = wwQuatIdentity();
	def.mass = 1.0;
	def.shape.type = WW_SHAPE_CAPSULE;
	def.shape.radius = 0.05;
	def.shape.halfLength = 0.1;
	def.friction = 0.6;
	def.floorContact = true;
	def.gravity = true;
	return def;
}

wwJointDef wwDefaultJointDef(void)
{
	wwJointDef def;
	memset(&def, 0, sizeof(def));
	def.type = WW_JOINT_BALL;
	def.frameA = wwQuatIdentity();
	def.frameB = wwQuatIdentity();
	def.coneAngle = 0.5 * 3.14159265358979323846;
	def.twistLower = -0.5;
	def.twistUpper = 0.5;
	def.driveHertz = 6.0;
	def.driveDampingRatio = 1.0;
	return def;
}

wwPhysWorldDef wwDefaultPhysWorldDef(void)
{
	wwPhysWorldDef def;
	memset(&def, 0, sizeof(def));
	def.gravity = ww_V3(0.0, 0.0, -9.81);
	def.timeStep = 1.0 / 60.0;
	def.substeps = 4;
	def.jointHertz = 60.0;
	def.jointDampingRatio = 5.0;
	def.contactHertz = 60.0;
	def.contactDampingRatio = 10.0;
	def.contactPushSpeed = 3.0;
	def.bodyCapacity = 256;
	def.jointCapacity = 256;
	def.contactCapacity = 1024;
	def.hitCapacity = 64;
	def.sleep = true;
	return def;
}

// ---- world ----

static bool ww_Finite3(wwVec3 v)
{
	return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

static bool ww_FiniteQ(wwQuat q)
{
	return isfinite(q.x) && isfinite(q.y) && isfinite(q.z) && isfinite(q.w);
}

wwPhysWorld* wwCreatePhysWorld(wwContext* context, const wwPhysWorldDef* def)
{
	if (!context || !def || !(def->timeStep > 0.0) || def->substeps < 1 || def->substeps > 64 || def->bodyCapacity < 1 ||
		def->bodyCapacity > 65536 || def->jointCapacity < 0 || def->jointCapacity > 65536 || def->contactCapacity < 0 ||
		def->contactCapacity > 1 << 20 || def->hitCapacity < 0 || def->hitCapacity > 1 << 16 || !ww_Finite3(def->gravity))
		return NULL;
	wwPhysWorld* w = ww_Alloc(context, sizeof(wwPhysWorld));
	if (!w)
		return NULL;
	memset(w, 0, sizeof(*w));
	w->context = context;
	w->def = *def;
	w->characterCapacity = def->bodyCapacity / WW_CHARACTER_BODY_COUNT;
	w->bodies = ww_Alloc(context, sizeof(wwPhysBody) * (size_t)def->bodyCapacity);
	w->joints = ww_Alloc(context, sizeof(wwPhysJoint) * (size_t)(def->jointCapacity + 1));
	w->solve = ww_Alloc(context, sizeof(wwJointSolve) * (size_t)(def->jointCapacity + 1));
	w->jointOrder = ww_Alloc(context, sizeof(int32_t) * (size_t)(def->jointCapacity + 1));
	w->contacts = ww_Alloc(context, sizeof(wwPhysContact) * (size_t)(def->contactCapacity + 1));
	w->reports = ww_Alloc(context, sizeof(wwBodyContact) * (size_t)(def->contactCapacity + 1));
	w->characters = ww_Alloc(context, sizeof(wwPhysCharacter) * (size_t)(w->characterCapacity + 1));
	w->hits = ww_Alloc(context, sizeof(wwCharacterHit) * (size_t)(def->hitCapacity + 1));
	w->floorRows = ww_Alloc(context, sizeof(wwFloorRow) * (size_t)def->bodyCapacity * WW_FLOOR_POINTS);
	w->floorRowStart = ww_Alloc(context, sizeof(int32_t) * (size_t)(def->bodyCapacity + 1));
	w->islands = ww_Alloc(context, sizeof(wwIsland) * (size_t)(w->characterCapacity + 1));
	w->bounds = ww_Alloc(context, sizeof(wwBodyBound) * (size_t)def->bodyCapacity);
	if (!w->bodies || !w->joints || !w->solve || !w->jointOrder || !w->contacts || !w->reports || !w->characters || !w->hits ||
		!w->floorRows || !w->floorRowStart || !w->islands || !w->bounds)
	{
		wwDestroyPhysWorld(w);
		return NULL;
	}
	w->h = def->timeStep / def->substeps;
	w->invH = 1.0 / w->h;
	w->jointSoft = ww_MakeSoft(def->jointHertz, def->jointDampingRatio, w->h);
	w->contactSoft = ww_MakeSoft(def->contactHertz, def->contactDampingRatio, w->h);
	return w;
}

void wwDestroyPhysWorld(wwPhysWorld* w)
{
	if (!w)
		return;
	wwContext* c = w->context;
	void* blocks[] = { w->bodies, w->joints, w->solve, w->jointOrder, w->contacts, w->reports, w->characters, w->hits,
		w->floorRows, w->floorRowStart, w->islands, w->bounds };
	for (size_t i = 0; i < sizeof(blocks) / sizeof(blocks[0]); ++i)
		if (blocks[i])
			ww_Free(c, blocks[i]);
	ww_Free(c, w);
}

// Principal moments of a solid capsule about its segment centre (z along the segment).
static wwVec3 ww_CapsuleInertia(double mass, double r, double hl)
{
	const double pi = 3.14159265358979323846;
	double l = 2.0 * hl;
	double vCyl = pi * r * r * l, vSph = 4.0 / 3.0 * pi * r * r * r;
	double mc = mass * vCyl / (vCyl + vSph), ms = mass * vSph / (vCyl + vSph);
	double iz = mc * r * r * 0.5 + ms * r * r * 0.4;
	// Hemispheres: own inertia 2/5 m r^2 (about their joint centre), shifted by hl plus 3r/8.
	double ix = mc * (3.0 * r * r + l * l) / 12.0 + ms * (0.4 * r * r + hl * hl + 0.75 * hl * r);
	return ww_V3(ix, ix, iz);
}

static void ww_SetFloorReach(wwPhysBody* b)
{
	b->floorReach = 0.0;
	for (int32_t k = 0; k < b->floorPointCount; ++k)
	{
		double reach = ww_Length3(b->floorLocal[k]) + b->floorRadius[k];
		b->floorReach = reach > b->floorReach ? reach : b->floorReach;
	}
}

static void ww_SetFloorPoints(wwPhysBody* b)
{
	wwVec3 o = b->shape.offset;
	if (b->shape.type == WW_SHAPE_CAPSULE)
	{
		b->floorPointCount = 2;
		b->floorLocal[0] = ww_V3(o.x, o.y, o.z - b->shape.halfLength);
		b->floorLocal[1] = ww_V3(o.x, o.y, o.z + b->shape.halfLength);
		b->floorRadius[0] = b->floorRadius[1] = b->shape.radius;
	}
	else
	{
		b->floorPointCount = 8;
		wwVec3 e = b->shape.halfExtents;
		for (int i = 0; i < 8; ++i)
		{
			b->floorLocal[i] = ww_Add3(o, ww_V3(i & 1 ? e.x : -e.x, i & 2 ? e.y : -e.y, i & 4 ? e.z : -e.z));
			b->floorRadius[i] = 0.0;
		}
	}
	ww_SetFloorReach(b);
}

int32_t wwPhysWorld_CreateBody(wwPhysWorld* w, const wwBodyDef* def)
{
	if (!w || !def || w->bodyCount >= w->def.bodyCapacity)
		return -1;
	const wwShape* s = &def->shape;
	bool shapeOk = s->type == WW_SHAPE_CAPSULE
		? (s->radius > 0.0 && s->halfLength >= 0.0 && isfinite(s->radius) && isfinite(s->halfLength))
		: (s->type == WW_SHAPE_BOX && s->halfExtents.x > 0.0 && s->halfExtents.y > 0.0 && s->halfExtents.z > 0.0 &&
			  ww_Finite3(s->halfExtents));
	if (!shapeOk || !ww_Finite3(s->offset) || !(def->mass >= 0.0) || !isfinite(def->mass) || !ww_Finite3(def->position) ||
		!ww_Finite3(def->linearVelocity) || !ww_Finite3(def->angularVelocity) || !ww_FiniteQ(def->rotation) ||
		!ww_Finite3(def->inertia) || def->inertia.x < 0.0 || def->inertia.y < 0.0 || def->inertia.z < 0.0 ||
		!(def->friction >= 0.0) || !isfinite(def->floorHeight))
		return -1;
	wwPhysBody* b = w->bodies + w->bodyCount;
	memset(b, 0, sizeof(*b));
	b->p = def->position;
	b->q = wwQuatNormalize(def->rotation);
	b->shape = *s;
	b->friction = def->friction;
	b->group = def->group;
	b->floorContact = def->floorContact;
	b->floorHeight = def->floorHeight;
	b->gravity = def->gravity;
	b->character = -1;
	b->parent = -1;
	if (def->mass > 0.0)
	{
		wwVec3 inertia = def->inertia;
		if (inertia.x == 0.0 && inertia.y == 0.0 && inertia.z == 0.0)
		{
			if (s->type == WW_SHAPE_CAPSULE)
			{
				inertia = ww_CapsuleInertia(def->mass, s->radius, s->halfLength);
				wwVec3 o = s->offset;
				inertia.x += def->mass * (o.y * o.y + o.z * o.z);
				inertia.y += def->mass * (o.x * o.x + o.z * o.z);
				inertia.z += def->mass * (o.x * o.x + o.y * o.y);
			}
			else
			{
				wwVec3 e = s->halfExtents;
				double k = def->mass / 3.0;
				wwVec3 o = s->offset;
				inertia = ww_V3(k * (e.y * e.y + e.z * e.z) + def->mass * (o.y * o.y + o.z * o.z),
					k * (e.x * e.x + e.z * e.z) + def->mass * (o.x * o.x + o.z * o.z),
					k * (e.x * e.x + e.y * e.y) + def->mass * (o.x * o.x + o.y * o.y));
			}
		}
		if (!(inertia.x > 0.0 && inertia.y > 0.0 && inertia.z > 0.0))
			return -1;
		b->invMass = 1.0 / def->mass;
		b->inertia = inertia;
		b->invInertia = ww_V3(1.0 / inertia.x, 1.0 / inertia.y, 1.0 / inertia.z);
		b->v = def->linearVelocity;
		b->w = def->angularVelocity;
	}
	b->invIw = ww_RotateDiag(b->q, b->invInertia);
	ww_SetFloorPoints(b);
	return w->bodyCount++;
}

// The parent's principal axes stay its own: the child's inertia (and both parallel-axis
// terms) are taken along the parent's axes, which is exact when the child's principal
// axes and its offset line up with them (a sword along the hand) and drops the
// products of inertia otherwise.
bool wwPhysWorld_AttachBody(wwPhysWorld* w, int32_t child, int32_t parent)
{
	if (!w || child < 0 || child >= w->bodyCount || parent < 0 || parent >= w->bodyCount || child == parent)
		return false;
	wwPhysBody* c = w->bodies + child;
	wwPhysBody* p = w->bodies + parent;
	if (c->invMass == 0.0 || p->invMass == 0.0 || c->parent >= 0 || p->parent >= 0 ||
		p->floorPointCount + c->floorPointCount > WW_FLOOR_POINTS)
		return false;
	double mc = 1.0 / c->invMass, mp = 1.0 / p->invMass, m = mc + mp;
	wwQuat pc = wwQuatConj(p->q);
	wwVec3 d = wwQuatRotate(pc, ww_Sub3(c->p, p->p)); // child's centre in the parent frame
	wwVec3 shift = ww_Scale3(mc / m, d); // the new centre of mass, parent frame
	wwQuat rel = wwQuatMul(pc, c->q);
	// Child inertia along the parent's axes: the diagonal of R diag(Ic) R^T.
	wwMat3 ic = ww_RotateDiag(rel, c->inertia);
	wwVec3 dp = ww_Scale3(-1.0, shift), dc = ww_Sub3(d, shift);
	wwVec3 inertia = {
		p->inertia.x + mp * (dp.y * dp.y + dp.z * dp.z) + ic.m[0] + mc * (dc.y * dc.y + dc.z * dc.z),
		p->inertia.y + mp * (dp.x * dp.x + dp.z * dp.z) + ic.m[4] + mc * (dc.x * dc.x + dc.z * dc.z),
		p->inertia.z + mp * (dp.x * dp.x + dp.y * dp.y) + ic.m[8] + mc * (dc.x * dc.x + dc.y * dc.y),
	};
	// Velocities: the pair's momentum is kept.
	p->v = ww_Scale3(1.0 / m, ww_Add3(ww_Scale3(mp, p->v), ww_Scale3(mc, c->v)));
	p->p = ww_Add3(p->p, wwQuatRotate(p->q, shift));
	p->shape.offset = ww_Sub3(p->shape.offset, shift);
	for (int32_t k = 0; k < p->floorPointCount; ++k)
		p->floorLocal[k] = ww_Sub3(p->floorLocal[k], shift);
	p->invMass = 1.0 / m;
	p->inertia = inertia;
	p->invInertia = ww_V3(1.0 / inertia.x, 1.0 / inertia.y, 1.0 / inertia.z);
	p->invIw = ww_RotateDiag(p->q, p->invInertia);
	c->parent = parent;
	c->attachP = wwQuatRotate(wwQuatConj(p->q), ww_Sub3(c->p, p->p));
	c->attachQ = rel;
	// The child's floor points become the parent's.
	if (c->floorContact)
	{
		p->floorContact = true;
		for (int32_t k = 0; k < c->floorPointCount; ++k)
		{
			p->floorLocal[p->floorPointCount] = ww_Add3(c->attachP, wwQuatRotate(rel, c->floorLocal[k]));
			p->floorRadius[p->floorPointCount] = c->floorRadius[k];
			p->floorPointCount++;
		}
	}
	ww_SetFloorReach(p);
	c->floorPointCount = 0;
	c->floorReach = 0.0;
	c->invMass = 0.0;
	c->invInertia = ww_V3(0, 0, 0);
	memset(&c->invIw, 0, sizeof(c->invIw));
	ww_UpdateAttached(w, 0, w->bodyCount);
	return true;
}

void ww_UpdateAttached(wwPhysWorld* w, int32_t body0, int32_t body1)
{
	for (int32_t i = body0; i < body1; ++i)
	{
		wwPhysBody* c = w->bodies + i;
		if (c->parent < 0)
			continue;
		const wwPhysBody* p = w->bodies + c->parent;
		wwVec3 r = wwQuatRotate(p->q, c->attachP);
		c->p = ww_Add3(p->p, r);
		c->q = wwQuatNormalize(wwQuatMul(p->q, c->attachQ));
		c->v = ww_Add3(p->v, ww_Cross3(p->w, r));
		c->w = p->w;
	}
}

int32_t wwPhysWorld_GetBodyCount(const wwPhysWorld* w)
{
	return w ? w->bodyCount : 0;
}

int32_t wwPhysWorld_GetJointCount(const wwPhysWorld* w)
{
	return w ? w->jointCount : 0;
}

uint64_t wwPhysWorld_GetTick(const wwPhysWorld* w)
{
	return w ? w->tick : 0;
}

static bool ww_ValidBody(const wwPhysWorld* w, int32_t body)
{
	return w && body >= 0 && body < w->bodyCount;
}

wwBodyState wwPhysWorld_GetBody(const wwPhysWorld* w, int32_t body)
{
	wwBodyState s;
	memset(&s, 0, sizeof(s));
	s.rotation = wwQuatIdentity();
	if (!ww_ValidBody(w, body))
		return s;
	const wwPhysBody* b = w->bodies + body;
	s.position = b->p;
	s.rotation = b->q;
	s.linearVelocity = b->v;
	s.angularVelocity = b->w;
	return s;
}

void wwPhysWorld_SetBody(wwPhysWorld* w, int32_t body, const wwBodyState* s)
{
	if (!ww_ValidBody(w, body) || !s || !ww_Finite3(s->position) || !ww_FiniteQ(s->rotation) || !ww_Finite3(s->linearVelocity) ||
		!ww_Finite3(s->angularVelocity))
		return;
	wwPhysBody* b = w->bodies + body;
	if (b->parent >= 0)
		return; // it follows its parent
	if (b->character >= 0)
		ww_WakeCharacter(w->characters + b->character);
	b->p = s->position;
	b->q = wwQuatNormalize(s->rotation);
	if (b->invMass > 0.0)
	{
		b->v = s->linearVelocity;
		b->w = s->angularVelocity;
	}
	b->invIw = ww_RotateDiag(b->q, b->invInertia);
	ww_UpdateAttached(w, 0, w->bodyCount);
}

double wwPhysWorld_GetBodyMass(const wwPhysWorld* w, int32_t body)
{
	return ww_ValidBody(w, body) && w->bodies[body].invMass > 0.0 ? 1.0 / w->bodies[body].invMass : 0.0;
}

double wwPhysWorld_GetBodyKineticEnergy(const wwPhysWorld* w, int32_t body)
{
	if (!ww_ValidBody(w, body) || w->bodies[body].invMass == 0.0)
		return 0.0;
	const wwPhysBody* b = w->bodies + body;
	if (b->parent >= 0)
		return 0.0; // counted in its parent's
	wwVec3 wl = wwQuatRotate(wwQuatConj(b->q), b->w);
	double rot = b->inertia.x * wl.x * wl.x + b->inertia.y * wl.y * wl.y + b->inertia.z * wl.z * wl.z;
	return 0.5 * ww_Dot3(b->v, b->v) / b->invMass + 0.5 * rot;
}

void wwPhysWorld_SetFloorHeight(wwPhysWorld* w, int32_t body, double height)
{
	if (ww_ValidBody(w, body) && isfinite(height))
		w->bodies[body].floorHeight = height;
}

// ---- the step ----

// Implicit gyroscopic torque (one Newton step of I (w' - w) + h w' x I w' = 0 in the
// body frame, Catto, "Numerical Methods", GDC 2015): keeps a tumbling asymmetric body
// from gaining energy, which the explicit term does.
static wwVec3 ww_SolveGyroscopic(const wwPhysBody* b, wwVec3 wWorld, double h)
{
	wwVec3 I = b->inertia;
	if (I.x == I.y)
	{
		// A body symmetric about its z axis a (a capsule, most of a figure): with d = Iz - Ix
		// and wz = a . w, f = h w x Iw = -h d wz (a x w) is across a, J's row along a is Iz
		// alone (dw along a is 0), and across a J is Ix - c (a x .) with c = h d wz, whose
		// inverse is (Ix + c (a x .)) / (Ix^2 + c^2): the same Newton step without the
		// body frame or a 3x3 inverse.
		wwVec3 a = ww_QAxisZ(b->q);
		double c = h * (I.z - I.x) * ww_Dot3(a, wWorld);
		wwVec3 f = ww_Scale3(-c, ww_Cross3(a, wWorld));
		wwVec3 dw = ww_Scale3(1.0 / (I.x * I.x + c * c), ww_MulAdd3(ww_Scale3(I.x, f), c, ww_Cross3(a, f)));
		return ww_Sub3(wWorld, dw);
	}
	wwQuat qc = wwQuatConj(b->q);
	wwVec3 w = wwQuatRotate(qc, wWorld);
	wwVec3 Iw = ww_V3(I.x * w.x, I.y * w.y, I.z * w.z);
	wwVec3 f = ww_Scale3(h, ww_Cross3(w, Iw));
	// J = I + h (skew(w) I - skew(I w)): its diagonal is I's (the skews' is zero).
	wwMat3 J = { {
		I.x,
		h * (-w.z * I.y + Iw.z),
		h * (w.y * I.z - Iw.y),
		h * (w.z * I.x - Iw.z),
		I.y,
		h * (-w.x * I.z + Iw.x),
		h * (-w.y * I.x + Iw.y),
		h * (w.x * I.y - Iw.x),
		I.z,
	} };
	// J is not symmetric: solve with the general inverse (cofactors, transposed).
	const double* m = J.m;
	double c00 = m[4] * m[8] - m[5] * m[7], c01 = m[5] * m[6] - m[3] * m[8], c02 = m[3] * m[7] - m[4] * m[6];
	double det = m[0] * c00 + m[1] * c01 + m[2] * c02;
	if (!(fabs(det) > 1e-300))
		return wWorld;
	double inv[9] = {
		c00,
		m[2] * m[7] - m[1] * m[8],
		m[1] * m[5] - m[2] * m[4],
		c01,
		m[0] * m[8] - m[2] * m[6],
		m[2] * m[3] - m[0] * m[5],
		c02,
		m[1] * m[6] - m[0] * m[7],
		m[0] * m[4] - m[1] * m[3],
	};
	wwVec3 dw = ww_V3((inv[0] * f.x + inv[1] * f.y + inv[2] * f.z) / det, (inv[3] * f.x + inv[4] * f.y + inv[5] * f.z) / det,
		(inv[6] * f.x + inv[7] * f.y + inv[8] * f.z) / det);
	return wwQuatRotate(b->q, ww_Sub3(w, dw));
}

static void ww_IntegrateVelocities(wwPhysWorld* w, const wwIsland* island)
{
	double h = w->h;
	double linear = 1.0 / (1.0 + h * w->def.linearDamping), angular = 1.0 / (1.0 + h * w->def.angularDamping);
	for (int32_t i = island->body0; i < island->body1; ++i)
	{
		wwPhysBody* b = w->bodies + i;
		if (b->invMass == 0.0)
			continue;
		if (b->gravity)
			b->v = ww_MulAdd3(b->v, h, w->def.gravity);
		b->v = ww_Scale3(linear, b->v);
		b->w = ww_Scale3(angular, ww_SolveGyroscopic(b, b->w, h));
	}
}

static void ww_IntegratePositions(wwPhysWorld* w, const wwIsland* island)
{
	double h = w->h;
	for (int32_t i = island->body0; i < island->body1; ++i)
	{
		wwPhysBody* b = w->bodies + i;
		if (b->invMass == 0.0)
			continue;
		b->p = ww_MulAdd3(b->p, h, b->v);
		// q' = q + h/2 (w, 0) q, then normalised (Box2D's b2IntegrateRotation in 3D).
		wwQuat wq = { b->w.x, b->w.y, b->w.z, 0.0 };
		wwQuat dq = wwQuatMul(wq, b->q);
		double s = 0.5 * h;
		b->q = wwQuatNormalize((wwQuat){ b->q.x + s * dq.x, b->q.y + s * dq.y, b->q.z + s * dq.z, b->q.w + s * dq.w });
	}
}

static void ww_RefreshInertia(wwPhysWorld* w, int32_t body0, int32_t body1)
{
	for (int32_t i = body0; i < body1; ++i)
	{
		wwPhysBody* b = w->bodies + i;
		if (b->invMass > 0.0)
			b->invIw = ww_RotateDiag(b->q, b->invInertia);
	}
}

// The islands of this tick: each character on its own when no body-body contact joins
// characters and every body belongs to one; else the whole world as one island. Islands
// share no body, so solving them one after the other gives the same numbers as solving
// them together, while a character's data stays in cache through its substeps.
static int32_t ww_BuildIslands(wwPhysWorld* w)
{
	bool split = w->contactCount == 0 && w->characterCount > 0;
	int32_t bodies = 0, joints = 0;
	for (int32_t i = 0; split && i < w->characterCount; ++i)
	{
		const wwPhysCharacter* c = w->characters + i;
		split = c->firstBody == bodies && c->firstJoint == joints;
		bodies += WW_CHARACTER_BODY_COUNT;
		joints += c->jointCount;
	}
	if (!split || bodies != w->bodyCount || joints != w->jointCount)
	{
		// One island: a sleeping character in it is solved, so it is woken.
		for (int32_t i = 0; i < w->characterCount; ++i)
			ww_WakeCharacter(w->characters + i);
		w->islands[0] = (wwIsland){ 0, w->bodyCount, 0, w->jointCount, 0, w->floorRowCount, true };
		return 1;
	}
	int32_t count = 0;
	for (int32_t i = 0; i < w->characterCount; ++i)
	{
		const wwPhysCharacter* c = w->characters + i;
		if (c->asleep)
			continue;
		int32_t b0 = c->firstBody, b1 = b0 + WW_CHARACTER_BODY_COUNT;
		w->islands[count++] =
			(wwIsland){ b0, b1, c->firstJoint, c->firstJoint + c->jointCount, w->floorRowStart[b0], w->floorRowStart[b1], false };
	}
	return count;
}

// Relax passes per substep. With soft point rows a standing figure needed three (two
// left 11 mm/s of velocity in bodies that did not move); with rigid ones (ww_SolvePoint)
// two leave under 3 mm/s. One lets a standing figure's feet walk (0.4 m in 8 s).
#define WW_RELAX_PASSES 2

// The joints are projected (ww_ProjectJoints) in every second substep and in the last.
// In the tick's first three the single sweep only held the joints' drift within the tick
// (the last substep's sweeps close them for the pose everyone sees); every second one
// holds it as well: on the bench move the tick's worst anchor gap 0.66 mm and limit
// overshoot 0.29 degrees (every substep: 0.57 mm, 0.25), for a sixth of the projection's
// cost. Projecting only in the last substep let the wrist end ticks 0.51 degrees past its
// cone.
#define WW_PROJECT_EVERY 2

// One island through all the substeps, in the order of Box2D v3's soft step.
static void ww_SolveIsland(wwPhysWorld* w, const wwIsland* island)
{
	// Whether the bodies have turned since the joints' arms and the floor rows were last
	// taken (after the move, for the relax passes): not when the substep before was not
	// projected, and then they are reused, the same numbers; after a projection, those of
	// the bodies it did not move are (ww_PrepareJoints, ww_PrepareFloor).
	bool turned = true;
	for (int32_t s = 0; s < w->def.substeps; ++s)
	{
		ww_PrepareJoints(w, island, s == 0, !turned);
		if (turned)
			ww_PrepareFloor(w, island, s > 0);
		ww_IntegrateVelocities(w, island);
		ww_WarmStartJoints(w, island);
		ww_WarmStartContacts(w, island);
		ww_SolveJoints(w, island, true, true);
		ww_SolveContacts(w, island, true);
		ww_IntegratePositions(w, island);
		ww_UpdateAttached(w, island->body0, island->body1);
		// Relax sees the joints and contacts where they now are (a speculative limit
		// measured before the move would let the joint close the old gap a second time).
		ww_RefreshInertia(w, island->body0, island->body1);
		ww_RefreshJoints(w, island);
		ww_PrepareFloor(w, island, false);
		ww_SolveJoints(w, island, false, true);
		ww_SolveContacts(w, island, false);
		for (int r = 1; r < WW_RELAX_PASSES; ++r)
		{
			ww_SolveJoints(w, island, false, false);
			ww_SolveContacts(w, island, false);
		}
		bool last = s == w->def.substeps - 1;
		turned = last || s % WW_PROJECT_EVERY == WW_PROJECT_EVERY - 1;
		if (turned)
		{
			ww_ProjectJoints(w, island, last);
			ww_UpdateAttached(w, island->body0, island->body1);
		}
		ww_FinishJointsSubstep(w, island);
		if (island->contacts)
			ww_FinishContactsSubstep(w);
	}
}

void wwPhysWorld_Step(wwPhysWorld* w)
{
	if (!w)
		return;
	ww_CharactersBeforeStep(w);
	ww_PrepareJointsTick(w);
	// The world inverse inertias are those the last step, a body's creation, SetBody or a
	// restore left: each refreshes them when it turns a body.
	ww_RefreshFloorPoints(w);
	ww_FindContacts(w);
	// A contact wakes a sleeping character it touches.
	for (int32_t i = 0; i < w->contactCount; ++i)
	{
		int32_t ca = w->bodies[w->contacts[i].a].character, cb = w->bodies[w->contacts[i].b].character;
		if (ca >= 0)
			ww_WakeCharacter(w->characters + ca);
		if (cb >= 0)
			ww_WakeCharacter(w->characters + cb);
	}
	int32_t islands = ww_BuildIslands(w);
	for (int32_t i = 0; i < islands; ++i)
		ww_SolveIsland(w, w->islands + i);
	// The inertias of the bodies the last substep's projection turned: every other body's
	// is the one its last move took (a body asleep has not turned), the same numbers.
	for (int32_t i = 0; i < w->bodyCount; ++i)
		if (w->bodies[i].movedAt > 1)
			ww_RefreshInertia(w, i, i + 1);
	ww_FinishJointsTick(w);
	ww_ReportContacts(w);
	w->tick++;
	ww_CharactersAfterStep(w);
}

// ---- state: one visitor for the hash, the snapshot and its check ----
// The state is every body's motion and contact impulses, every joint's impulses, target
// and budget, every character's targets, strength, floor and balance state, and the
// tick. Body-body contacts are rebuilt every tick from positions, so they are not state.

#define WW_FNV_OFFSET 0xcbf29ce484222325ull
#define WW_FNV_PRIME 0x100000001b3ull
#define WW_PHYS_MAGIC 0x48505757u // "WWPH"
#define WW_PHYS_VERSION 3u

typedef enum wwVisitMode
{
	WW_VISIT_HASH,
	WW_VISIT_SIZE,
	WW_VISIT_WRITE,
	WW_VISIT_CHECK,
	WW_VISIT_READ,
} wwVisitMode;

typedef struct wwVisit
{
	wwVisitMode mode;
	uint64_t hash;
	uint8_t* out;
	const uint8_t* in;
	size_t at, size;
	bool bad;
	size_t badAt;
} wwVisit;

static void ww_VisitWord(wwVisit* v, uint64_t* word, bool isDouble, bool isBool)
{
	switch (v->mode)
	{
		case WW_VISIT_HASH:
			for (int i = 0; i < 8; ++i)
			{
				v->hash ^= (uint8_t)(*word >> (8 * i));
				v->hash *= WW_FNV_PRIME;
			}
			return;
		case WW_VISIT_SIZE:
			break;
		case WW_VISIT_WRITE:
			for (int i = 0; i < 8; ++i)
				v->out[v->at + i] = (uint8_t)(*word >> (8 * i));
			break;
		case WW_VISIT_CHECK:
		case WW_VISIT_READ:
		{
			if (v->at + 8 > v->size)
			{
				v->bad = true;
				return;
			}
			uint64_t x = 0;
			for (int i = 0; i < 8; ++i)
				x |= (uint64_t)v->in[v->at + i] << (8 * i);
			double d;
			memcpy(&d, &x, 8);
			if (!v->bad && ((isDouble && !isfinite(d)) || (isBool && x > 1)))
			{
				v->bad = true;
				v->badAt = v->at;
			}
			if (v->mode == WW_VISIT_READ)
				*word = x;
			break;
		}
	}
	v->at += 8;
}

static void ww_VisitF(wwVisit* v, double* x)
{
	uint64_t bits;
	memcpy(&bits, x, 8);
	ww_VisitWord(v, &bits, true, false);
	if (v->mode == WW_VISIT_READ)
		memcpy(x, &bits, 8);
}

static void ww_VisitV(wwVisit* v, wwVec3* x)
{
	ww_VisitF(v, &x->x);
	ww_VisitF(v, &x->y);
	ww_VisitF(v, &x->z);
}

static void ww_VisitQ(wwVisit* v, wwQuat* q)
{
	size_t at = v->at;
	ww_VisitF(v, &q->x);
	ww_VisitF(v, &q->y);
	ww_VisitF(v, &q->z);
	ww_VisitF(v, &q->w);
	// A rotation must be a unit quaternion.
	if ((v->mode == WW_VISIT_CHECK || v->mode == WW_VISIT_READ) && !v->bad && v->at <= v->size)
	{
		wwQuat r;
		memcpy(&r.x, v->in + at, 8);
		memcpy(&r.y, v->in + at + 8, 8);
		memcpy(&r.z, v->in + at + 16, 8);
		memcpy(&r.w, v->in + at + 24, 8);
		double n = r.x * r.x + r.y * r.y + r.z * r.z + r.w * r.w;
		if (!(fabs(n - 1.0) < 1e-6))
		{
			v->bad = true;
			v->badAt = at;
		}
	}
}

static void ww_VisitB(wwVisit* v, bool* x)
{
	uint64_t word = *x ? 1u : 0u;
	ww_VisitWord(v, &word, false, true);
	if (v->mode == WW_VISIT_READ)
		*x = word != 0;
}

static void ww_VisitState(wwPhysWorld* w, wwVisit* v)
{
	for (int32_t i = 0; i < w->bodyCount; ++i)
	{
		wwPhysBody* b = w->bodies + i;
		ww_VisitV(v, &b->p);
		ww_VisitQ(v, &b->q);
		ww_VisitV(v, &b->v);
		ww_VisitV(v, &b->w);
		ww_VisitF(v, &b->floorHeight);
		for (int32_t k = 0; k < b->floorPointCount; ++k)
		{
			ww_VisitB(v, &b->floorActive[k]);
			ww_VisitF(v, &b->floorNormal[k]);
			ww_VisitF(v, &b->floorTangentX[k]);
			ww_VisitF(v, &b->floorTangentY[k]);
		}
	}
	for (int32_t i = 0; i < w->jointCount; ++i)
	{
		wwPhysJoint* j = w->joints + i;
		ww_VisitQ(v, &j->target);
		ww_VisitF(v, &j->maxTorque);
		ww_VisitV(v, &j->pointImpulse);
		ww_VisitV(v, &j->lockImpulse);
		ww_VisitF(v, &j->coneImpulse);
		ww_VisitF(v, &j->lowerImpulse);
		ww_VisitF(v, &j->upperImpulse);
		ww_VisitV(v, &j->driveImpulse);
	}
	for (int32_t i = 0; i < w->characterCount; ++i)
	{
		wwPhysCharacter* c = w->characters + i;
		ww_VisitF(v, &c->def.strength);
		ww_VisitF(v, &c->def.floorHeight);
		ww_VisitF(v, &c->leanX);
		ww_VisitF(v, &c->leanY);
		// Where the character faces and stands: its unit carries it (wwCharacter_Carry), the balance and IK read it.
		ww_VisitQ(v, &c->facing);
		ww_VisitV(v, &c->def.position);
		ww_VisitF(v, &c->def.facing);
		ww_VisitB(v, &c->asleep);
		uint64_t rest = (uint64_t)c->restTicks;
		ww_VisitWord(v, &rest, false, false);
		if (v->mode == WW_VISIT_READ)
			c->restTicks = rest > 1000000u ? 1000000 : (int32_t)rest;
		for (int t = 0; t < WW_TARGET_COUNT; ++t)
		{
			ww_VisitB(v, &c->targetActive[t]);
			ww_VisitV(v, &c->target[t]);
		}
	}
}

static void ww_VisitHeader(wwPhysWorld* w, wwVisit* v)
{
	uint64_t words[5] = { WW_PHYS_MAGIC | (uint64_t)WW_PHYS_VERSION << 32, (uint64_t)w->bodyCount, (uint64_t)w->jointCount,
		(uint64_t)w->characterCount, w->tick };
	for (int i = 0; i < 5; ++i)
		ww_VisitWord(v, &words[i], false, false);
}

uint64_t wwPhysWorld_Hash(const wwPhysWorld* world)
{
	if (!world)
		return 0;
	wwPhysWorld* w = (wwPhysWorld*)world; // the hash visitor only reads
	wwVisit v = { .mode = WW_VISIT_HASH, .hash = WW_FNV_OFFSET };
	ww_VisitHeader(w, &v);
	ww_VisitState(w, &v);
	return v.hash;
}

size_t wwPhysWorld_GetSnapshotSize(const wwPhysWorld* world)
{
	if (!world)
		return 0;
	wwVisit v = { .mode = WW_VISIT_SIZE };
	ww_VisitHeader((wwPhysWorld*)world, &v);
	ww_VisitState((wwPhysWorld*)world, &v);
	return v.at;
}

size_t wwPhysWorld_Snapshot(const wwPhysWorld* world, void* bytes, size_t capacity)
{
	size_t size = wwPhysWorld_GetSnapshotSize(world);
	if (!world || !bytes || size == 0 || capacity < size)
		return 0;
	wwVisit v = { .mode = WW_VISIT_WRITE, .out = bytes };
	ww_VisitHeader((wwPhysWorld*)world, &v);
	ww_VisitState((wwPhysWorld*)world, &v);
	return v.at;
}

wwPhysRestoreError wwPhysWorld_Restore(wwPhysWorld* w, const void* bytes, size_t size, size_t* errorOffset)
{
	size_t ignored;
	if (!errorOffset)
		errorOffset = &ignored;
	*errorOffset = 0;
	if (!w || !bytes || size < 40)
		return WW_PHYS_RESTORE_TRUNCATED;
	const uint8_t* p = bytes;
	uint64_t header[5];
	for (int i = 0; i < 5; ++i)
	{
		header[i] = 0;
		for (int k = 0; k < 8; ++k)
			header[i] |= (uint64_t)p[8 * i + k] << (8 * k);
	}
	if (header[0] != (WW_PHYS_MAGIC | (uint64_t)WW_PHYS_VERSION << 32))
		return WW_PHYS_RESTORE_BAD_MAGIC;
	if (header[1] != (uint64_t)w->bodyCount || header[2] != (uint64_t)w->jointCount || header[3] != (uint64_t)w->characterCount)
	{
		*errorOffset = 8;
		return WW_PHYS_RESTORE_SHAPE_MISMATCH;
	}
	size_t need = wwPhysWorld_GetSnapshotSize(w);
	if (size < need)
	{
		*errorOffset = size;
		return WW_PHYS_RESTORE_TRUNCATED;
	}
	wwVisit check = { .mode = WW_VISIT_CHECK, .in = p, .size = size, .at = 40 };
	ww_VisitState(w, &check);
	if (check.bad)
	{
		*errorOffset = check.badAt;
		return WW_PHYS_RESTORE_BAD_VALUE;
	}
	wwVisit read = { .mode = WW_VISIT_READ, .in = p, .size = size, .at = 40 };
	ww_VisitState(w, &read);
	w->tick = header[4];
	ww_RefreshInertia(w, 0, w->bodyCount);
	ww_UpdateAttached(w, 0, w->bodyCount);
	return WW_PHYS_RESTORE_OK;
}

wwShape wwPhysWorld_GetBodyShape(const wwPhysWorld* w, int32_t body)
{
	wwShape s;
	memset(&s, 0, sizeof(s));
	return ww_ValidBody(w, body) ? w->bodies[body].shape : s;
}
