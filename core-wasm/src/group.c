// Groups and formations. A group has an anchor that follows the group's path at the
// pace of its slowest (and most lagging) member; each member steers to its slot,
// anchor + offset rotated by the facing. The facing turns at a limited rate, so the
// formation wheels around its anchor. A portal narrower than the formation breaks
// it: members path on their own to their slots beyond the gap, then it re-forms.
#include "world_core.h"

#include <math.h>

#define WW_PI 3.14159265358979323846

static double ww_WrapAngle(double a)
{
	while (a > WW_PI)
		a -= 2.0 * WW_PI;
	while (a <= -WW_PI)
		a += 2.0 * WW_PI;
	return a;
}

static wwGroupId ww_MakeGroupId(const wwWorld* w, uint32_t slot)
{
	wwGroupId id = { (uint16_t)(slot + 1), ww_WorldIndex1(w), w->groups[slot].generation };
	return id;
}

// The rules of wwWorld_CreateGroup and wwGroup_SetDef: a known shape, finite positive
// spacing and turn rate, a finite facing, and custom slots that are given and finite.
static bool ww_GroupDefIsValid(const wwGroupDef* def)
{
	if (def == NULL || def->shape > WW_FORMATION_CUSTOM || !(def->spacing > 0.0) || !isfinite(def->spacing) ||
		!(def->turnRate > 0.0) || !isfinite(def->turnRate) || !isfinite(def->facing) || def->slotCount > WW_MAX_FORMATION_SLOTS ||
		(def->shape == WW_FORMATION_CUSTOM && (def->slots == NULL || def->slotCount == 0)))
		return false;
	if (def->shape == WW_FORMATION_CUSTOM)
	{
		for (uint32_t i = 0; i < def->slotCount; ++i)
		{
			if (!isfinite(def->slots[i].x) || !isfinite(def->slots[i].y))
				return false;
		}
	}
	return true;
}

wwGroupId wwWorld_CreateGroup(wwContext* context, wwWorldId id, const wwGroupDef* def)
{
	wwWorld* w = ww_GetWorld(context, id);
	if (w == NULL || !ww_GroupDefIsValid(def))
		return wwNullGroupId;
	uint32_t slot = WW_NO_INDEX;
	for (uint32_t i = 0; i < w->s.groupCount && slot == WW_NO_INDEX; ++i)
	{
		if (!w->groups[i].alive)
			slot = i;
	}
	if (slot == WW_NO_INDEX)
	{
		if (w->s.groupCount >= WW_MAX_GROUPS ||
			!ww_GrowArray(context, (void**)&w->groups, &w->groupCapacity, w->s.groupCount + 1, sizeof(wwGroup)))
			return wwNullGroupId;
		slot = w->s.groupCount++;
		w->groups[slot].generation = 1;
	}
	uint32_t first = w->s.slotOffsetCount;
	uint32_t custom = def->shape == WW_FORMATION_CUSTOM ? def->slotCount : 0;
	if (custom > 0)
	{
		if (!ww_GrowArray(context, (void**)&w->slotOffsets, &w->slotOffsetCapacity, first + custom, sizeof(wwVec2)))
			return wwNullGroupId;
		memcpy(w->slotOffsets + first, def->slots, sizeof(wwVec2) * custom);
		w->s.slotOffsetCount += custom;
	}
	wwGroup* g = w->groups + slot;
	uint16_t generation = g->generation;
	memset(g, 0, sizeof(*g));
	g->generation = generation;
	g->alive = 1;
	g->shape = (uint32_t)def->shape;
	g->spacing = def->spacing;
	g->turnRate = def->turnRate;
	g->facing = def->facing;
	g->targetFacing = def->facing;
	g->firstSlot = first;
	g->slotCount = custom;
	g->narrowCorner = WW_NO_INDEX;
	g->mode = WW_GROUP_IDLE;
	return ww_MakeGroupId(w, slot);
}

void wwWorld_DestroyGroup(wwContext* context, wwGroupId id)
{
	wwWorld* w;
	wwGroup* g = ww_GetGroup(context, id, &w);
	if (g == NULL)
		return;
	uint32_t slot = id.index1 - 1;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (u->alive && u->group == slot)
		{
			u->group = WW_NO_INDEX;
			if (u->order == WW_ORDER_FORMATION)
			{
				u->order = WW_ORDER_NONE;
				u->state = WW_UNIT_IDLE;
			}
		}
	}
	uint16_t generation = (uint16_t)(g->generation + 1);
	memset(g, 0, sizeof(*g));
	g->generation = generation > 0x7fff ? 1 : generation;
	g->narrowCorner = WW_NO_INDEX;
}

bool wwGroup_AddUnit(wwContext* context, wwGroupId gid, wwUnitId uid)
{
	wwWorld* w;
	wwWorld* wu;
	wwGroup* g = ww_GetGroup(context, gid, &w);
	wwUnit* u = ww_GetUnit(context, uid, &wu);
	if (g == NULL || u == NULL || w != wu)
		return false;
	uint32_t slot = gid.index1 - 1;
	if (u->group == slot)
		return true;
	if (u->group != WW_NO_INDEX)
		wwGroup_RemoveUnit(context, ww_MakeGroupId(w, u->group), uid);
	u->group = slot;
	u->groupIndex = g->memberCount++;
	return true;
}

bool wwGroup_RemoveUnit(wwContext* context, wwGroupId gid, wwUnitId uid)
{
	wwWorld* w;
	wwWorld* wu;
	wwGroup* g = ww_GetGroup(context, gid, &w);
	wwUnit* u = ww_GetUnit(context, uid, &wu);
	if (g == NULL || u == NULL || w != wu || u->group != (uint32_t)(gid.index1 - 1))
		return false;
	// A member the group was moving (to its slot, or to a re-form slot of a broken
	// formation) has no order of its own left: it stops where it is.
	bool moved = u->order == WW_ORDER_FORMATION || (g->mode == WW_GROUP_BROKEN && u->order == WW_ORDER_MOVE);
	u->group = WW_NO_INDEX;
	u->groupIndex = 0;
	if (moved)
		wwUnit_Stop(context, uid);
	return true;
}

// Offset of member rank i of n (x forward, y left of the facing).
static wwVec2 ww_SlotOffset(const wwWorld* w, const wwGroup* g, uint32_t i, uint32_t n)
{
	double s = g->spacing;
	switch (g->shape)
	{
		case WW_FORMATION_LINE:
			return wwMakeVec2(0.0, (0.5 * (double)(n - 1) - (double)i) * s);
		case WW_FORMATION_WEDGE:
		{
			if (i == 0)
				return wwMakeVec2(0.0, 0.0);
			double k = (double)((i + 1) / 2);
			return wwMakeVec2(-k * s, (i & 1) ? k * s : -k * s);
		}
		case WW_FORMATION_CUSTOM:
			if (i < g->slotCount)
				return w->slotOffsets[g->firstSlot + i];
			__attribute__((fallthrough)); // extra members stand in a box
		default:
		{
			uint32_t cols = 1;
			while (cols * cols < n)
				cols++;
			uint32_t rows = (n + cols - 1) / cols;
			uint32_t row = i / cols, col = i % cols;
			return wwMakeVec2((0.5 * (double)(rows - 1) - (double)row) * s, (0.5 * (double)(cols - 1) - (double)col) * s);
		}
	}
}

static wwVec2 ww_SlotPosition(double ax, double ay, double facing, double ox, double oy)
{
	double c = wwCos(facing), s = wwSin(facing);
	return wwMakeVec2(ax + c * ox - s * oy, ay + s * ox + c * oy);
}

// Gives the n members their offsets in the formation frame: the shape's slots in rank
// (slot) order, or for a loose group where each stands now relative to (cx, cy). Sets
// the group's width (extent across the facing plus the largest hard radius on each
// side); returns the members laid out.
static uint32_t ww_LayOut(wwWorld* w, uint32_t slot, double cx, double cy, uint32_t n)
{
	wwGroup* g = w->groups + slot;
	g->settled = 0; // new offsets: an arrived group places its slots again
	uint32_t rank = 0;
	double minY = INFINITY, maxY = -INFINITY, maxHard = 0.0;
	double c = wwCos(g->facing), s = wwSin(g->facing);
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (!u->alive || u->group != slot)
			continue;
		wwVec2 off;
		if (g->shape == WW_FORMATION_NONE)
		{
			double rx = u->x - cx, ry = u->y - cy;
			off = wwMakeVec2(c * rx + s * ry, -s * rx + c * ry);
		}
		else
			off = ww_SlotOffset(w, g, rank, n);
		u->offX = off.x;
		u->offY = off.y;
		minY = ww_Min(minY, off.y);
		maxY = ww_Max(maxY, off.y);
		maxHard = ww_Max(maxHard, u->hard);
		rank++;
	}
	g->width = maxY - minY + 2.0 * maxHard;
	return rank;
}

static uint32_t ww_MemberCount(const wwWorld* w, uint32_t slot)
{
	uint32_t n = 0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
		n += w->units[i].alive && w->units[i].group == slot;
	return n;
}

bool wwGroup_SetDef(wwContext* context, wwGroupId gid, const wwGroupDef* def)
{
	wwWorld* w;
	wwGroup* g = ww_GetGroup(context, gid, &w);
	if (g == NULL || !ww_GroupDefIsValid(def))
		return false;
	uint32_t slot = gid.index1 - 1;
	if (def->shape == WW_FORMATION_CUSTOM && def->slotCount > g->slotCount)
	{
		// More custom slots than the group had: a new run at the end of the world's
		// offsets (the old run stays unused; groups are few and edits rare).
		uint32_t first = w->s.slotOffsetCount;
		if (!ww_GrowArray(context, (void**)&w->slotOffsets, &w->slotOffsetCapacity, first + def->slotCount, sizeof(wwVec2)))
			return false;
		w->s.slotOffsetCount += def->slotCount;
		g->firstSlot = first;
	}
	if (def->shape == WW_FORMATION_CUSTOM)
	{
		memcpy(w->slotOffsets + g->firstSlot, def->slots, sizeof(wwVec2) * def->slotCount);
		g->slotCount = def->slotCount;
	}
	bool keepLoose = g->shape == WW_FORMATION_NONE && def->shape == WW_FORMATION_NONE;
	g->shape = (uint32_t)def->shape;
	g->spacing = def->spacing;
	g->turnRate = def->turnRate;
	if (g->mode == WW_GROUP_IDLE)
	{
		// No group order yet: the facing is still the initial one.
		g->facing = def->facing;
		g->targetFacing = def->facing;
		return true;
	}
	if (g->mode == WW_GROUP_FAILED || keepLoose)
		return true;
	// A group order in progress: the members take their new slots at once.
	ww_LayOut(w, slot, g->anchorX, g->anchorY, ww_MemberCount(w, slot));
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (!u->alive || u->group != slot || u->order != WW_ORDER_FORMATION)
			continue;
		u->predDirty = 1;
		if (g->mode == WW_GROUP_ARRIVED && u->state == WW_UNIT_REACHED_GOAL)
			u->state = WW_UNIT_MOVING; // walk to the new slot
	}
	return true;
}

bool wwGroup_MoveTo(wwContext* context, wwGroupId gid, wwVec2 goal)
{
	wwWorld* w;
	wwGroup* g = ww_GetGroup(context, gid, &w);
	if (g == NULL || !isfinite(goal.x) || !isfinite(goal.y))
		return false;
	uint32_t slot = gid.index1 - 1;
	uint32_t n = 0;
	double cx = 0.0, cy = 0.0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->group == slot)
		{
			cx += u->x;
			cy += u->y;
			n++;
		}
	}
	if (n == 0)
		return false;
	cx /= n;
	cy /= n;
	g->anchorX = cx;
	g->anchorY = cy;
	g->goalX = goal.x;
	g->goalY = goal.y;
	double toGoal = wwAtan2(goal.y - cy, goal.x - cx);
	if (g->mode == WW_GROUP_IDLE && g->breakCount == 0 && g->shape == WW_FORMATION_NONE)
		g->facing = toGoal;
	uint32_t rank = ww_LayOut(w, slot, cx, cy, n);
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (!u->alive || u->group != slot)
			continue;
		u->order = WW_ORDER_FORMATION;
		u->orderSerial += 1;
		u->moveOut = 0;
		u->avoiding = 0;
		u->state = WW_UNIT_WAITING_FOR_PATH;
		u->predDirty = 1;
		w->paths[i].orderCount = 0;
		w->paths[i].cornerCount = 0;
	}
	g->memberCount = g->memberCount > rank ? g->memberCount : rank;
	g->mode = WW_GROUP_WAITING_FOR_PATH;
	g->pathPending = 1;
	ww_RequestPath(w, slot | 0x80000000u);
	return true;
}

// Largest radius, tallest height and lowest step among the members: the group's path body.
static void ww_GroupBody(const wwWorld* w, uint32_t slot, double* radius, double* height, double* step)
{
	*radius = 0.0;
	*height = 0.0;
	*step = INFINITY;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->group == slot)
		{
			*radius = ww_Max(*radius, u->hard);
			*height = ww_Max(*height, u->height);
			*step = ww_Min(*step, u->stepHeight);
		}
	}
	if (*step == INFINITY)
		*step = 0.0;
}

static void ww_SetMembers(wwWorld* w, uint32_t slot, uint8_t state)
{
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (u->alive && u->group == slot && u->order == WW_ORDER_FORMATION)
		{
			u->state = state;
			u->predDirty = 1;
		}
	}
}

void ww_GroupPathReady(wwWorld* w, uint32_t slot, const wwLevel* level, uint32_t* expanded)
{
	wwGroup* g = w->groups + slot;
	g->pathPending = 0;
	double radius, height, step;
	ww_GroupBody(w, slot, &radius, &height, &step);
	bool partial;
	uint64_t mask;
	uint32_t narrow;
	bool ok = ww_FindPath(w, level, wwMakeVec2(g->anchorX, g->anchorY), wwMakeVec2(g->goalX, g->goalY), radius, height, step,
		g->cornerX, g->cornerY, &g->cornerCount, &partial, &mask, expanded, g->width, &narrow);
	g->cornerIndex = 0;
	g->narrowCorner = narrow;
	g->mode = ok ? WW_GROUP_FORMED : WW_GROUP_FAILED;
	ww_SetMembers(w, slot, ok ? WW_UNIT_MOVING : WW_UNIT_PATH_FAILED);
}

typedef struct wwGroupTally
{
	double lag; // worst member distance from its slot
	double minSpeed; // slowest member's top speed
	double minDecel;
	double maxHard; // largest member hard radius
	uint32_t alive, done;
} wwGroupTally;

// Break: members go on their own to their slots around (rx, ry) facing `facing`; when
// all are there the formation re-forms (ww_Reform).
static bool ww_PlaceSlots(wwWorld* w, const wwLevel* level, uint32_t gi, double cx, double cy, double facing, wwVec2* spots);

static void ww_BreakTo(wwWorld* w, const wwLevel* level, uint32_t slot, double rx, double ry, double facing)
{
	wwGroup* g = w->groups + slot;
	g->reformX = rx;
	g->reformY = ry;
	g->reformFacing = facing;
	g->mode = WW_GROUP_BROKEN;
	g->breakCount += 1;
	g->brokenTick = w->s.tick;
	g->jamTicks = 0;
	// Each member its own spot round the re-form point (two sent to one point would both
	// stop short of it, one counting the other as holding its goal).
	wwVec2* spots = w->s.unitCount > 0 ? ww_Alloc(w->context, sizeof(wwVec2) * w->s.unitCount) : NULL;
	bool placed = spots != NULL && ww_PlaceSlots(w, level, slot, rx, ry, facing, spots);
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (!u->alive || u->group != slot || u->order != WW_ORDER_FORMATION)
			continue;
		wwVec2 p = placed ? spots[i] : ww_SlotPosition(rx, ry, facing, u->offX, u->offY);
		if (ww_LocateIndexed(level, p.x, p.y) < 0)
			p = wwMakeVec2(rx, ry);
		wwUnitPath* path = w->paths + i;
		path->orderX[0] = p.x;
		path->orderY[0] = p.y;
		path->orderCount = 1;
		path->orderIndex = 0;
		u->order = WW_ORDER_MOVE;
		u->orderSerial += 1;
		ww_SetUnitPathToPoint(w, i);
	}
	ww_Free(w->context, spots);
}

// A jammed formation (members held far from their slots for WW_JAM_TICKS, e.g. two
// formations crossing each other) breaks and re-forms at its goal: its members then
// thread through the crowd one by one, as at a narrow door.
#define WW_JAM_TICKS 90

static void ww_BreakForJam(wwWorld* w, const wwLevel* level, uint32_t slot)
{
	wwGroup* g = w->groups + slot;
	double fx = g->anchorX, fy = g->anchorY;
	if (g->cornerCount >= 2)
	{
		fx = g->cornerX[g->cornerCount - 2];
		fy = g->cornerY[g->cornerCount - 2];
	}
	double dx = g->goalX - fx, dy = g->goalY - fy;
	double facing = dx * dx + dy * dy > 1e-12 ? wwAtan2(dy, dx) : g->facing;
	ww_BreakTo(w, level, slot, g->goalX, g->goalY, facing);
}

// Break before a narrow portal: members go on their own to their slots beyond it.
static void ww_BreakFormation(wwWorld* w, const wwLevel* level, uint32_t slot)
{
	wwGroup* g = w->groups + slot;
	uint32_t k = g->narrowCorner;
	double mx = g->cornerX[k], my = g->cornerY[k];
	double nx = k + 1 < g->cornerCount ? g->cornerX[k + 1] : g->goalX, ny = k + 1 < g->cornerCount ? g->cornerY[k + 1] : g->goalY;
	double dx = nx - mx, dy = ny - my, len = sqrt(dx * dx + dy * dy);
	if (len < 1e-9)
	{
		dx = wwCos(g->facing);
		dy = wwSin(g->facing);
		len = 1.0;
	}
	dx /= len;
	dy /= len;
	// Depth of the formation decides how far past the gap it re-forms.
	double minX = 0.0, maxX = 0.0, maxHard = 0.0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->group == slot)
		{
			minX = ww_Min(minX, u->offX);
			maxX = ww_Max(maxX, u->offX);
			maxHard = ww_Max(maxHard, u->hard);
		}
	}
	// The whole depth past the corner, so the rear slots are clear of the gap too (with
	// half of it the rear rank re-formed inside a deep door and blocked it).
	double ahead = (maxX - minX) + g->spacing + 2.0 * maxHard;
	if (ahead > len && k + 1 >= g->cornerCount)
		ahead = len; // the goal is just past the gap
	double rx = mx + dx * ahead, ry = my + dy * ahead;
	if (ww_LocateIndexed(level, rx, ry) < 0)
	{
		rx = nx;
		ry = ny;
	}
	ww_BreakTo(w, level, slot, rx, ry, wwAtan2(dy, dx));
}

static void ww_Reform(wwWorld* w, uint32_t slot)
{
	wwGroup* g = w->groups + slot;
	g->anchorX = g->reformX;
	g->anchorY = g->reformY;
	g->facing = g->reformFacing;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (u->alive && u->group == slot && u->order == WW_ORDER_MOVE)
		{
			// A new order: making way ends with it (the serial forgets the record that would
			// have sent it back, and a member left aside kept the formation from arriving).
			u->order = WW_ORDER_FORMATION;
			u->orderSerial += 1;
			if (u->moveOut == 1)
				u->moveOut = 2; // back to where it stood: its record is forgotten
			u->state = WW_UNIT_WAITING_FOR_PATH;
			u->predDirty = 1;
		}
	}
	g->mode = WW_GROUP_WAITING_FOR_PATH;
	g->pathPending = 1;
	ww_RequestPath(w, slot | 0x80000000u);
}

static void ww_AdvanceAnchor(wwWorld* w, uint32_t slot, const wwGroupTally* t)
{
	wwGroup* g = w->groups + slot;
	double dt = w->dt;
	if (g->cornerIndex >= g->cornerCount)
	{
		g->mode = WW_GROUP_ARRIVED;
		g->speed = 0.0;
		return;
	}
	double tx = g->cornerX[g->cornerIndex], ty = g->cornerY[g->cornerIndex];
	double dx = tx - g->anchorX, dy = ty - g->anchorY, dist = sqrt(dx * dx + dy * dy);
	// Wheel: the facing turns toward the heading at a rate the outer slots can keep up with.
	double maxRadius = 0.0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->group == slot)
			maxRadius = ww_Max(maxRadius, sqrt(u->offX * u->offX + u->offY * u->offY));
	}
	if (dist > 1e-6)
		g->targetFacing = wwAtan2(dy, dx);
	double rate = g->turnRate;
	if (maxRadius > 0.0 && 0.7 * t->minSpeed / maxRadius < rate)
		rate = 0.7 * t->minSpeed / maxRadius;
	double diff = ww_WrapAngle(g->targetFacing - g->facing);
	double turn = rate * dt;
	g->facing = ww_WrapAngle(g->facing + (diff > turn ? turn : (diff < -turn ? -turn : diff)));
	double speed = 0.8 * t->minSpeed;
	double align = wwCos(diff);
	speed *= align > 0.15 ? align : 0.15; // slow while wheeling through a large turn
	double slack = g->spacing * 0.5;
	if (t->lag > slack)
		speed *= ww_Clamp(1.0 - (t->lag - slack) / (2.0 * g->spacing), 0.1, 1.0); // wait for stragglers
	bool last = g->cornerIndex + 1 == g->cornerCount;
	if (last)
	{
		double brake = sqrt(2.0 * t->minDecel * 0.5 * dist);
		if (brake < speed)
			speed = brake;
	}
	double step = speed * dt;
	if (step >= dist)
	{
		g->anchorX = tx;
		g->anchorY = ty;
		g->cornerIndex += 1;
		if (g->cornerIndex >= g->cornerCount)
		{
			g->mode = WW_GROUP_ARRIVED;
			speed = 0.0;
		}
	}
	else
	{
		g->anchorX += dx / dist * step;
		g->anchorY += dy / dist * step;
	}
	g->speed = speed;
}

// A final slot a member of `hard` radius can stand on: in a sector, at arm's length
// from the walls, clear of the `placed` slots so far and of units standing there that
// are not ours.
static bool ww_SlotIsFree(const wwWorld* w, const wwLevel* level, uint32_t gi, double hard, double arrive, const wwVec2* placed,
	uint32_t placedCount, double x, double y)
{
	double spacing = w->groups[gi].spacing;
	wwWallHit hit;
	if (ww_LocateIndexed(level, x, y) < 0 || ww_NearestWallWithin(level, wwMakeVec2(x, y), hard, NULL, &hit))
		return false;
	for (uint32_t i = 0; i < placedCount; ++i)
	{
		// Room for two bodies and the arrive distance (neighbours that stop that far off
		// their spots still leave a way onto this one), but no more than the formation's own
		// spacing asks: a close formation keeps its shape.
		double dx = placed[i].x - x, dy = placed[i].y - y, m = ww_Max(2.0 * hard, ww_Min(2.0 * hard + arrive, spacing));
		if (dx * dx + dy * dy < m * m)
			return false;
	}
	if (w->gridW == 0)
		return true;
	// The grid is last tick's: good enough for units that stand still.
	double reach = hard + w->gridCell;
	wwCellWalk walk = ww_WalkCells(w, x - reach, y - reach, x + reach, y + reach);
	for (const wwCellEntry* e; (e = ww_NextEntry(&walk)) != NULL;)
	{
		if (e->moving || w->units[e->unit].group == gi)
			continue;
		double dx = e->x - x, dy = e->y - y, m = hard + e->hard;
		if (dx * dx + dy * dy < m * m)
			return false;
	}
	return true;
}

// Can member u walk from where it stands to (x, y)? (A path for its size joins them.)
static bool ww_SlotReachable(wwWorld* w, const wwLevel* level, const wwUnit* u, double x, double y)
{
	double cx[WW_MAX_PATH_POINTS], cy[WW_MAX_PATH_POINTS];
	uint32_t count = 0, expanded = 0;
	bool partial = false;
	uint64_t mask = 0;
	return ww_FindPath(w, level, wwMakeVec2(u->x, u->y), wwMakeVec2(x, y), u->hard, u->height, u->stepHeight, cx, cy, &count,
		&partial, &mask, &expanded, 0.0, NULL);
}

// Spots for the members round (cx, cy) at `facing`, placed member by member (creation
// order): a member's formation spot if it is free and the member can walk there, else
// the nearest such spot (rings of half a hard radius, up to two spacings out), so no
// two spots overlap and none lies against a wall, inside a pillar or where a path
// cannot reach. spots[i] for unit i (members only). False when out of memory.
static bool ww_PlaceSlots(wwWorld* w, const wwLevel* level, uint32_t gi, double cx, double cy, double facing, wwVec2* spots)
{
	wwGroup* g = w->groups + gi;
	uint32_t n = 0;
	double hard = 0.0, arrive = 0.0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->group == gi && u->order == WW_ORDER_FORMATION)
		{
			n++;
			hard = ww_Max(hard, u->hard);
			arrive = ww_Max(arrive, u->arrive);
		}
	}
	wwVec2* placed = n > 0 ? ww_Alloc(w->context, sizeof(wwVec2) * n) : NULL;
	if (placed == NULL)
		return false;
	n = 0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (!u->alive || u->group != gi || u->order != WW_ORDER_FORMATION)
			continue;
		wwVec2 spot = ww_SlotPosition(cx, cy, facing, u->offX, u->offY);
		if (!ww_SlotIsFree(w, level, gi, hard, arrive, placed, n, spot.x, spot.y) ||
			!ww_SlotReachable(w, level, u, spot.x, spot.y))
		{
			// Two spacings out; eight where the formation's spot lies outside the level (the end
			// of a line along a wall): the nearest free spot inside can be farther than two
			// spacings once the members placed before took those round it, and a spot left
			// outside is one its member never reaches.
			double step = 0.5 * hard;
			bool outside = ww_LocateIndexed(level, spot.x, spot.y) < 0;
			uint32_t rings = (uint32_t)ceil((outside ? 8.0 : 2.0) * g->spacing / step);
			bool found = false;
			for (uint32_t r = 1; r <= rings && !found; ++r)
			{
				uint32_t around = 6u * r; // about one spot per step of arc
				for (uint32_t k = 0; k < around && !found; ++k)
				{
					double a = 6.283185307179586 * (double)k / (double)around;
					double x = spot.x + wwCos(a) * step * r, y = spot.y + wwSin(a) * step * r;
					if (ww_SlotIsFree(w, level, gi, hard, arrive, placed, n, x, y) && ww_SlotReachable(w, level, u, x, y))
					{
						spot = wwMakeVec2(x, y);
						found = true;
					}
				}
			}
		}
		placed[n++] = spot;
	}
	for (uint32_t i = 0, k = 0; i < w->s.unitCount; ++i)
		if (w->units[i].alive && w->units[i].group == gi && w->units[i].order == WW_ORDER_FORMATION)
			spots[i] = placed[k++];
	ww_Free(w->context, placed);
	return true;
}

// On arrival the slots stop following the anchor and are placed once (ww_PlaceSlots),
// so every member has a spot it can stand on and reach.
static void ww_SettleSlots(wwWorld* w, const wwLevel* level, uint32_t gi)
{
	wwGroup* g = w->groups + gi;
	g->settled = 1;
	wwVec2* spots = w->s.unitCount > 0 ? ww_Alloc(w->context, sizeof(wwVec2) * w->s.unitCount) : NULL;
	if (spots == NULL || !ww_PlaceSlots(w, level, gi, g->anchorX, g->anchorY, g->facing, spots))
	{
		ww_Free(w->context, spots);
		return; // nobody to place, or out of memory: the slots stay where the formation puts them
	}
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		if (u->alive && u->group == gi && u->order == WW_ORDER_FORMATION)
		{
			u->slotX = spots[i].x;
			u->slotY = spots[i].y;
		}
	}
	ww_Free(w->context, spots);
}

// While broken: a member that reached its re-form spot and was pushed or sent aside off
// it (and is not going back on its own) is no longer there: it walks back.
static void ww_ReturnToSpots(wwWorld* w, uint32_t gi)
{
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		wwUnit* u = w->units + i;
		const wwUnitPath* p = w->paths + i;
		if (!u->alive || u->group != gi || u->order != WW_ORDER_MOVE || u->state != WW_UNIT_REACHED_GOAL || u->moveOut != 0 ||
			p->orderCount == 0)
			continue;
		double x = p->orderX[p->orderCount - 1], y = p->orderY[p->orderCount - 1], dx = x - u->x, dy = y - u->y;
		if (dx * dx + dy * dy > u->soft * u->soft && !ww_GoalTaken(w, i, x, y))
			ww_SetUnitPathToPoint(w, i);
	}
}

// Ticks after a group's arrival when a member still short of its slot may count as
// arrived within two soft radii of it (it cannot get closer: it would jitter for ever).
#define WW_LATE_ARRIVAL_TICKS 300

void ww_UpdateGroups(wwWorld* w, const wwLevel* level)
{
	if (w->s.groupCount == 0)
		return;
	wwGroupTally* tally = ww_Alloc(w->context, sizeof(wwGroupTally) * w->s.groupCount);
	if (tally == NULL)
		return;
	for (uint32_t g = 0; g < w->s.groupCount; ++g)
	{
		tally[g].lag = 0.0;
		tally[g].minSpeed = INFINITY;
		tally[g].minDecel = INFINITY;
		tally[g].maxHard = 0.0;
		tally[g].alive = tally[g].done = 0;
	}
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (!u->alive || u->group == WW_NO_INDEX)
			continue;
		wwGroupTally* t = tally + u->group;
		t->alive++;
		t->minSpeed = ww_Min(t->minSpeed, u->maxSpeed);
		t->minDecel = ww_Min(t->minDecel, u->decel);
		t->maxHard = ww_Max(t->maxHard, u->hard);
		// How far the members are behind their slots (the anchor waits for them). Not
		// counted: a member whose slot lies outside the level (a wide line along a wall),
		// which cannot catch up until the slots are placed on arrival.
		if (u->order == WW_ORDER_FORMATION && ww_LocateIndexed(level, u->slotX, u->slotY) >= 0)
		{
			double dx = u->slotX - u->x, dy = u->slotY - u->y;
			t->lag = ww_Max(t->lag, sqrt(dx * dx + dy * dy));
		}
		if (u->state == WW_UNIT_REACHED_GOAL || u->state == WW_UNIT_PATH_FAILED || u->state == WW_UNIT_IDLE)
			t->done++;
	}
	for (uint32_t gi = 0; gi < w->s.groupCount; ++gi)
	{
		wwGroup* g = w->groups + gi;
		if (!g->alive)
			continue;
		if (tally[gi].alive == 0)
		{
			g->mode = WW_GROUP_IDLE;
			continue;
		}
		if (g->mode == WW_GROUP_FORMED)
		{
			if (g->narrowCorner != WW_NO_INDEX && g->cornerIndex == g->narrowCorner)
			{
				double dx = g->cornerX[g->cornerIndex] - g->anchorX, dy = g->cornerY[g->cornerIndex] - g->anchorY;
				double reach = 0.5 * g->width + g->spacing;
				if (dx * dx + dy * dy <= reach * reach)
				{
					ww_BreakFormation(w, level, gi);
					continue;
				}
			}
			ww_AdvanceAnchor(w, gi, tally + gi);
			g->jamTicks = tally[gi].lag > 2.0 * g->spacing + 2.0 * tally[gi].maxHard ? g->jamTicks + 1 : 0;
			if (g->mode == WW_GROUP_FORMED && g->jamTicks >= WW_JAM_TICKS)
			{
				ww_BreakForJam(w, level, gi);
				continue;
			}
		}
		else if (g->mode == WW_GROUP_BROKEN)
		{
			ww_ReturnToSpots(w, gi);
			bool timeout = (double)(w->s.tick - g->brokenTick) * w->dt > 30.0;
			if (tally[gi].done >= tally[gi].alive || timeout)
				ww_Reform(w, gi);
			continue;
		}
		if (g->mode != WW_GROUP_ARRIVED)
			g->settled = 0;
		if (g->mode != WW_GROUP_FORMED && g->mode != WW_GROUP_ARRIVED)
			continue;
		if (g->mode == WW_GROUP_ARRIVED && !g->settled)
		{
			ww_SettleSlots(w, level, gi);
			g->jamTicks = 0; // from here on: ticks since the group arrived
		}
		else if (g->mode == WW_GROUP_ARRIVED && g->jamTicks <= WW_LATE_ARRIVAL_TICKS)
			g->jamTicks += 1;
		// Slots follow the anchor and the facing (until they are settled on arrival).
		double c = wwCos(g->facing), s = wwSin(g->facing);
		for (uint32_t i = 0; i < w->s.unitCount; ++i)
		{
			wwUnit* u = w->units + i;
			if (!u->alive || u->group != gi || u->order != WW_ORDER_FORMATION)
				continue;
			if (!g->settled)
			{
				u->slotX = g->anchorX + c * u->offX - s * u->offY;
				u->slotY = g->anchorY + s * u->offX + c * u->offY;
			}
			u->slotSpeed = g->mode == WW_GROUP_FORMED ? g->speed : 0.0;
			if (g->mode == WW_GROUP_ARRIVED && u->state == WW_UNIT_REACHED_GOAL && u->moveOut == 0)
			{
				// Pushed or sent aside off its slot after arriving (and not going back on its
				// own): no longer there, it walks back.
				double dx = u->slotX - u->x, dy = u->slotY - u->y;
				if (dx * dx + dy * dy > u->soft * u->soft && !ww_GoalTaken(w, i, u->slotX, u->slotY))
				{
					u->state = WW_UNIT_MOVING;
					u->predDirty = 1;
				}
			}
			if (g->mode == WW_GROUP_ARRIVED && u->state == WW_UNIT_MOVING)
			{
				// At its slot; or held off it close by while a unit that has stopped stands on it
				// (for a while, or WW_LATE_ARRIVAL_TICKS after the group arrived, within two soft
				// radii). A member short of a free slot (jammed in a doorway, say) is not there.
				double dx = u->slotX - u->x, dy = u->slotY - u->y, d2 = dx * dx + dy * dy;
				bool near = (u->blockedTicks > 60 && d2 < u->soft * u->soft) ||
					(g->jamTicks > WW_LATE_ARRIVAL_TICKS && d2 < 4.0 * u->soft * u->soft);
				if (d2 <= u->arrive * u->arrive || (near && ww_GoalTaken(w, i, u->slotX, u->slotY)))
				{
					// There: an escape or a detour under way would walk it off again (the escape
					// steers before the slot does), reporting ReachedGoal away from its slot.
					u->state = WW_UNIT_REACHED_GOAL;
					u->escapeTicks = 0;
					u->avoiding = 0;
					u->predDirty = 1;
				}
			}
		}
	}
	ww_Free(w->context, tally);
}

bool wwGroup_GetState(const wwContext* context, wwGroupId id, wwGroupState* out)
{
	wwWorld* w;
	const wwGroup* g = ww_GetGroup(context, id, &w);
	if (g == NULL || out == NULL)
		return false;
	out->anchor = wwMakeVec2(g->anchorX, g->anchorY);
	out->facing = g->facing;
	out->mode = (wwGroupMode)g->mode;
	out->breakCount = g->breakCount;
	out->width = g->width;
	uint32_t n = 0;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
		n += w->units[i].alive && w->units[i].group == (uint32_t)(id.index1 - 1);
	out->memberCount = n;
	return true;
}

bool wwGroup_GetSlot(const wwContext* context, wwGroupId id, uint32_t index, wwVec2* out)
{
	wwWorld* w;
	const wwGroup* g = ww_GetGroup(context, id, &w);
	if (g == NULL || out == NULL)
		return false;
	uint32_t slot = id.index1 - 1;
	for (uint32_t i = 0; i < w->s.unitCount; ++i)
	{
		const wwUnit* u = w->units + i;
		if (u->alive && u->group == slot && u->groupIndex == index)
		{
			// Where the member really goes: settled on arrival (moved off a wall, say); while
			// broken, its slot round the re-form point (its own move order); else the formation's.
			if (g->settled && u->order == WW_ORDER_FORMATION)
				*out = wwMakeVec2(u->slotX, u->slotY);
			else if (g->mode == WW_GROUP_BROKEN && u->order == WW_ORDER_MOVE && w->paths[i].orderCount > 0)
				*out = wwMakeVec2(w->paths[i].orderX[0], w->paths[i].orderY[0]);
			else
				*out = ww_SlotPosition(g->anchorX, g->anchorY, g->facing, u->offX, u->offY);
			return true;
		}
	}
	return false;
}
