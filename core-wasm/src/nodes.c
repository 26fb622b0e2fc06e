// Doom's node builder: BSP (segs, subsectors, nodes), blockmap and reject size.
//
// The tree is built top down without recursion: a task is a run of seg indices in
// `order`; the task on top of the stack always owns the end of `order`, so a
// partition rewrites its run in place as [front | back] (one longer per split) and
// pushes the two halves. Split vertices are rounded to whole map units at once
// (VERTEXES holds integers), so what the builder classifies is what the engine
// reads. docs/doom-export.md explains the splitter choice.
#include "ww/nodes.h"

#include "core.h"

#include <math.h>

// A point closer than this to a partition line counts as on it (map units). Split
// vertices are rounded to whole units, so a piece of a line can sit up to 0.71 units
// off that line; this keeps such pieces collinear with the line they came from.
#define WW_NODES_ON_LINE 0.75
#define WW_NODES_MAX_COORD 32767
#define WW_NODES_MAX_SECTORS 32767

typedef struct ww_Task
{
	uint32_t start, count;
	int32_t parent; // node index, -1 for the root
	int32_t slot; // 0 front child, 1 back child
} ww_Task;

typedef struct ww_Part
{
	double x, y, dx, dy;
	double onLine; // WW_NODES_ON_LINE scaled by the direction's length
} ww_Part;

typedef struct ww_Ends
{
	double x1, y1, x2, y2;
} ww_Ends;

typedef struct ww_Builder
{
	wwContext* context;
	const wwNodesDef* def;
	wwNodesResult* result;
	wwNodeBuild* out;
	uint32_t vertexCapacity;
	uint32_t* vertexHash; // split vertices by position: index + 1, 0 empty
	uint32_t vertexHashCapacity; // power of two
	wwNodeSeg* segs; // every seg piece made so far
	uint32_t segCount, segCapacity;
	ww_Ends* ends; // per seg: its end points (what classification reads, kept close)
	uint32_t endsCapacity;
	uint32_t* order;
	uint32_t orderCapacity;
	uint32_t* scratch; // the fronts of a run being partitioned
	uint32_t scratchCapacity;
	uint32_t* backs; // its backs
	uint32_t backsCapacity;
	ww_Task* tasks;
	uint32_t taskCount, taskCapacity;
	uint32_t segCapacityOut, subsectorCapacity, nodeCapacity;
	bool failed;
} ww_Builder;

wwNodesDef wwDefaultNodesDef(void)
{
	wwNodesDef def;
	memset(&def, 0, sizeof def);
	def.candidates = 32;
	def.splitCost = 8;
	def.workBudget = 400000000u;
	return def;
}

// ---- errors and growable arrays ----

static void ww_Fail(ww_Builder* b, wwNodesError code, const char* text, const char* what, int64_t index, const char* more)
{
	if (b->failed)
		return;
	b->failed = true;
	b->result->code = code;
	wwStr s = { b->result->message, sizeof b->result->message, 0 };
	b->result->message[0] = 0;
	ww_StrAppend(&s, text);
	if (what != NULL)
	{
		ww_StrAppend(&s, what);
		ww_StrAppendInt(&s, index);
	}
	if (more != NULL)
		ww_StrAppend(&s, more);
}

static bool ww_Grow(ww_Builder* b, void** array, uint32_t* capacity, uint64_t need, size_t elementSize)
{
	if (need <= *capacity)
		return true;
	uint64_t next = *capacity < 16 ? 16 : (uint64_t)*capacity * 2;
	while (next < need)
		next *= 2;
	if (next > 0x7fffffffu / elementSize)
	{
		ww_Fail(b, WW_NODES_OUT_OF_MEMORY, "the node builder needs more memory than a 32-bit array holds", NULL, 0, NULL);
		return false;
	}
	void* grown = ww_Alloc(b->context, (size_t)next * elementSize);
	if (grown == NULL)
	{
		ww_Fail(b, WW_NODES_OUT_OF_MEMORY, "out of memory building nodes", NULL, 0, NULL);
		return false;
	}
	if (*array != NULL)
	{
		memcpy(grown, *array, (size_t)*capacity * elementSize);
		ww_Free(b->context, *array);
	}
	*array = grown;
	*capacity = (uint32_t)next;
	return true;
}

// ---- vertices ----

static uint32_t ww_HashPoint(int32_t x, int32_t y)
{
	uint32_t h = (uint32_t)x * 0x9E3779B1u ^ ((uint32_t)y * 0x85EBCA77u);
	return h ^ (h >> 15);
}

static bool ww_RehashVertices(ww_Builder* b, uint32_t capacity)
{
	uint32_t* table = ww_Alloc(b->context, (size_t)capacity * sizeof *table);
	if (table == NULL)
	{
		ww_Fail(b, WW_NODES_OUT_OF_MEMORY, "out of memory building nodes", NULL, 0, NULL);
		return false;
	}
	memset(table, 0, (size_t)capacity * sizeof *table);
	for (uint32_t v = b->out->inputVertexCount; v < b->out->vertexCount; v++)
	{
		uint32_t h = ww_HashPoint(b->out->vertices[v].x, b->out->vertices[v].y) & (capacity - 1);
		while (table[h] != 0)
			h = (h + 1) & (capacity - 1);
		table[h] = v + 1;
	}
	if (b->vertexHash != NULL)
		ww_Free(b->context, b->vertexHash);
	b->vertexHash = table;
	b->vertexHashCapacity = capacity;
	return true;
}

// The split vertex at (x, y): one already made there, or a new one.
static int32_t ww_SplitVertex(ww_Builder* b, int32_t x, int32_t y)
{
	uint32_t splitVertices = b->out->vertexCount - b->out->inputVertexCount;
	if ((splitVertices + 1) * 2 > b->vertexHashCapacity &&
		!ww_RehashVertices(b, b->vertexHashCapacity < 64 ? 64 : b->vertexHashCapacity * 2))
		return -1;
	uint32_t mask = b->vertexHashCapacity - 1;
	uint32_t h = ww_HashPoint(x, y) & mask;
	while (b->vertexHash[h] != 0)
	{
		const wwNodeVertex* v = &b->out->vertices[b->vertexHash[h] - 1];
		if (v->x == x && v->y == y)
			return (int32_t)(b->vertexHash[h] - 1);
		h = (h + 1) & mask;
	}
	if (!ww_Grow(b, (void**)&b->out->vertices, &b->vertexCapacity, (uint64_t)b->out->vertexCount + 1, sizeof(wwNodeVertex)))
		return -1;
	uint32_t index = b->out->vertexCount++;
	b->out->vertices[index].x = x;
	b->out->vertices[index].y = y;
	b->vertexHash[h] = index + 1;
	return (int32_t)index;
}

// ---- angles ----

// atan(t) for 0 <= t <= 1 with +, *, / and sqrt only (the same bits natively and in wasm):
// two half-angle reductions bring t below tan(pi/16), where a short series is enough
// for a 16-bit binary angle.
static double ww_AtanUnit(double t)
{
	for (int i = 0; i < 2; i++)
		t = t / (1.0 + sqrt(1.0 + t * t));
	double t2 = t * t;
	double series = t * (1.0 - t2 * (1.0 / 3.0 - t2 * (1.0 / 5.0 - t2 * (1.0 / 7.0 - t2 / 9.0))));
	return 4.0 * series;
}

// Binary angle of (dx, dy): 0x10000 per turn, counter-clockwise from +x.
static uint16_t ww_BinaryAngle(double dx, double dy)
{
	const double pi = 3.14159265358979323846;
	double ax = fabs(dx), ay = fabs(dy);
	if (ax == 0.0 && ay == 0.0)
		return 0;
	double a = ay <= ax ? ww_AtanUnit(ay / ax) : pi / 2.0 - ww_AtanUnit(ax / ay);
	if (dx < 0.0)
		a = pi - a;
	if (dy < 0.0)
		a = 2.0 * pi - a;
	double units = floor(a * (65536.0 / (2.0 * pi)) + 0.5);
	return (uint16_t)((uint32_t)units & 0xffffu);
}

// ---- segs ----

// The line a seg lies on, directed as the seg runs: its linedef, exact.
static void ww_SegLine(const ww_Builder* b, const wwNodeSeg* seg, wwNodeVertex* from, wwNodeVertex* to)
{
	const wwNodeLine* line = &b->def->lines[seg->line];
	wwNodeVertex v1 = b->def->vertices[line->v1], v2 = b->def->vertices[line->v2];
	*from = seg->side == 0 ? v1 : v2;
	*to = seg->side == 0 ? v2 : v1;
}

static int32_t ww_RoundDistance(double dx, double dy)
{
	return (int32_t)floor(sqrt(dx * dx + dy * dy) + 0.5);
}

static bool ww_MakeSegs(ww_Builder* b)
{
	const wwNodesDef* def = b->def;
	for (uint32_t i = 0; i < def->lineCount; i++)
	{
		const wwNodeLine* line = &def->lines[i];
		wwNodeVertex v1 = def->vertices[line->v1], v2 = def->vertices[line->v2];
		if (v1.x == v2.x && v1.y == v2.y)
			continue; // a zero-length line bounds nothing; it stays a linedef
		for (int side = 0; side < 2; side++)
		{
			int32_t sector = side == 0 ? line->frontSector : line->backSector;
			if (sector == WW_NODES_NO_SIDE)
				continue;
			if (!ww_Grow(b, (void**)&b->segs, &b->segCapacity, (uint64_t)b->segCount + 1, sizeof(wwNodeSeg)) ||
				!ww_Grow(b, (void**)&b->ends, &b->endsCapacity, (uint64_t)b->segCount + 1, sizeof(ww_Ends)))
				return false;
			wwNodeVertex from = side == 0 ? v1 : v2, to = side == 0 ? v2 : v1;
			ww_Ends ends = { from.x, from.y, to.x, to.y };
			b->ends[b->segCount] = ends;
			wwNodeSeg* seg = &b->segs[b->segCount++];
			seg->v1 = side == 0 ? line->v1 : line->v2;
			seg->v2 = side == 0 ? line->v2 : line->v1;
			seg->angle = ww_BinaryAngle(side == 0 ? v2.x - v1.x : v1.x - v2.x, side == 0 ? v2.y - v1.y : v1.y - v2.y);
			seg->line = (int32_t)i;
			seg->side = side;
			seg->offset = 0;
			seg->sector = sector;
		}
	}
	if (b->segCount == 0)
	{
		ww_Fail(b, WW_NODES_BAD_INPUT, "the map has no linedef with a side and a length, so there is nothing to build nodes from",
			NULL, 0, NULL);
		return false;
	}
	return true;
}

// ---- partition choice ----

static ww_Part ww_PartOf(const ww_Builder* b, const wwNodeSeg* seg)
{
	wwNodeVertex from, to;
	ww_SegLine(b, seg, &from, &to);
	ww_Part p;
	p.x = from.x;
	p.y = from.y;
	p.dx = (double)to.x - from.x;
	p.dy = (double)to.y - from.y;
	p.onLine = WW_NODES_ON_LINE * sqrt(p.dx * p.dx + p.dy * p.dy);
	return p;
}

// > 0: right of the partition (its front), scaled by the direction's length.
static double ww_SideValue(const ww_Part* p, const wwNodeVertex* v)
{
	return p->dy * ((double)v->x - p->x) - p->dx * ((double)v->y - p->y);
}

typedef enum ww_SegSide
{
	WW_SEG_FRONT,
	WW_SEG_BACK,
	WW_SEG_SPLIT,
} ww_SegSide;

static ww_SegSide ww_ClassifySeg(const ww_Builder* b, const ww_Part* p, uint32_t index, double* s1, double* s2)
{
	const ww_Ends* e = &b->ends[index];
	double v1 = p->dy * (e->x1 - p->x) - p->dx * (e->y1 - p->y);
	double v2 = p->dy * (e->x2 - p->x) - p->dx * (e->y2 - p->y);
	*s1 = v1;
	*s2 = v2;
	int side1 = v1 > p->onLine ? 1 : (v1 < -p->onLine ? -1 : 0);
	int side2 = v2 > p->onLine ? 1 : (v2 < -p->onLine ? -1 : 0);
	if (side1 == 0 && side2 == 0)
	{
		// On the line: a seg running with the partition has its sector on the right.
		double dot = p->dx * (e->x2 - e->x1) + p->dy * (e->y2 - e->y1);
		return dot > 0.0 ? WW_SEG_FRONT : WW_SEG_BACK;
	}
	if (side1 >= 0 && side2 >= 0)
		return WW_SEG_FRONT;
	if (side1 <= 0 && side2 <= 0)
		return WW_SEG_BACK;
	return WW_SEG_SPLIT;
}

// Cost of partitioning run [start, start + count) by p: splits * splitCost +
// |front - back|; -1 when p does not divide it (nothing behind, nothing split) or the
// cost passes `bound`.
static int64_t ww_PartitionCost(ww_Builder* b, const ww_Part* p, uint32_t start, uint32_t count, int64_t bound)
{
	int64_t front = 0, back = 0, splits = 0;
	int64_t splitCost = b->def->splitCost;
	const uint32_t* order = &b->order[start];
	for (uint32_t i = 0; i < count; i++)
	{
		double s1, s2;
		ww_SegSide side = ww_ClassifySeg(b, p, order[i], &s1, &s2);
		if (side == WW_SEG_FRONT)
			front++;
		else if (side == WW_SEG_BACK)
			back++;
		else
			splits++;
		// What the rest can no longer make up: the splits so far, and the imbalance
		// beyond what the remaining segs could even out.
		if (bound >= 0 && (i & 15) == 15)
		{
			int64_t imbalance = (front > back ? front - back : back - front) - (int64_t)(count - 1 - i);
			if (splits * splitCost + (imbalance > 0 ? imbalance : 0) > bound)
			{
				b->out->work += i + 1;
				return -1;
			}
		}
	}
	b->out->work += count;
	if (back == 0 && splits == 0)
		return -1;
	int64_t cost = splits * splitCost + (front > back ? front - back : back - front);
	return bound >= 0 && cost > bound ? -1 : cost;
}

// The seg whose line best divides the run, or -1 when the run is convex (no seg has
// another behind it or crossing its line), -2 when the work budget ran out. A sample first; the whole run only when
// the sample found no divider.
static int64_t ww_ChoosePartition(ww_Builder* b, uint32_t start, uint32_t count)
{
	uint32_t sample = b->def->candidates < 1 ? 1 : b->def->candidates;
	int64_t bestCost = -1, best = -1;
	bool sampled = count > sample;
	uint32_t tries = sampled ? sample : count;
	for (uint32_t k = 0; k < tries; k++)
	{
		uint32_t i = sampled ? (uint32_t)((uint64_t)k * count / sample) : k;
		ww_Part p = ww_PartOf(b, &b->segs[b->order[start + i]]);
		int64_t cost = ww_PartitionCost(b, &p, start, count, bestCost);
		if (cost >= 0 && (bestCost < 0 || cost < bestCost))
		{
			bestCost = cost;
			best = i;
		}
	}
	for (uint32_t i = 0; best < 0 && sampled && i < count; i++)
	{
		if (b->out->work > b->def->workBudget)
			return -2;
		ww_Part p = ww_PartOf(b, &b->segs[b->order[start + i]]);
		if (ww_PartitionCost(b, &p, start, count, -1) >= 0)
			best = i;
	}
	return best;
}

// ---- partitioning a run ----

// Cuts seg `index` where the partition crosses its linedef, at the nearest whole
// point (so every seg end stays within 0.71 units of its linedef); the new piece
// (the far half) is appended to the segs. Returns its index, -1 when the rounded
// point is not strictly inside the seg (then nothing is cut), -2 on failure.
static int64_t ww_SplitSeg(ww_Builder* b, const ww_Part* p, uint32_t index, double s1, double s2)
{
	wwNodeVertex a = b->out->vertices[b->segs[index].v1];
	wwNodeVertex c = b->out->vertices[b->segs[index].v2];
	wwNodeVertex from, to;
	ww_SegLine(b, &b->segs[index], &from, &to);
	double f = ww_SideValue(p, &from), g = ww_SideValue(p, &to);
	double ex, ey;
	if (f != g)
	{
		double t = f / (f - g);
		ex = from.x + t * ((double)to.x - from.x);
		ey = from.y + t * ((double)to.y - from.y);
	}
	else // the linedef runs parallel to the partition: cut the seg's own chord
	{
		double t = s1 / (s1 - s2);
		ex = a.x + t * ((double)c.x - a.x);
		ey = a.y + t * ((double)c.y - a.y);
	}
	int32_t x = (int32_t)floor(ex + 0.5);
	int32_t y = (int32_t)floor(ey + 0.5);
	double along = ((double)x - a.x) * ((double)c.x - a.x) + ((double)y - a.y) * ((double)c.y - a.y);
	double length2 = ((double)c.x - a.x) * ((double)c.x - a.x) + ((double)c.y - a.y) * ((double)c.y - a.y);
	if (along <= 0.0 || along >= length2 || (x == a.x && y == a.y) || (x == c.x && y == c.y))
		return -1;
	int32_t vertex = ww_SplitVertex(b, x, y);
	if (vertex < 0 || !ww_Grow(b, (void**)&b->segs, &b->segCapacity, (uint64_t)b->segCount + 1, sizeof(wwNodeSeg)) ||
		!ww_Grow(b, (void**)&b->ends, &b->endsCapacity, (uint64_t)b->segCount + 1, sizeof(ww_Ends)))
		return -2;
	ww_Ends pieceEnds = { x, y, b->ends[index].x2, b->ends[index].y2 };
	b->ends[b->segCount] = pieceEnds;
	b->ends[index].x2 = x;
	b->ends[index].y2 = y;
	wwNodeSeg* seg = &b->segs[index];
	wwNodeSeg* piece = &b->segs[b->segCount];
	*piece = *seg;
	piece->v1 = vertex;
	seg->v2 = vertex;
	piece->offset = ww_RoundDistance((double)x - from.x, (double)y - from.y);
	b->out->splits++;
	return b->segCount++;
}

// Rewrites run [start, start + count) as [front | back]; returns false on failure.
// A split seg keeps its first half; the other half is appended to the run, so the
// loop classifies it in turn (it lies on one side, its cut end on the line).
static bool ww_Partition(
	ww_Builder* b, const ww_Part* p, uint32_t start, uint32_t count, uint32_t* frontCount, uint32_t* backCount)
{
	uint32_t fronts = 0, backs = 0;
	for (uint32_t i = 0; i < count; i++)
	{
		uint32_t index = b->order[start + i];
		double s1, s2;
		ww_SegSide side = ww_ClassifySeg(b, p, index, &s1, &s2);
		if (side == WW_SEG_SPLIT)
		{
			int64_t piece = ww_SplitSeg(b, p, index, s1, s2);
			if (piece == -2)
				return false;
			if (piece >= 0)
			{
				if (!ww_Grow(b, (void**)&b->order, &b->orderCapacity, (uint64_t)start + count + 1, sizeof(uint32_t)))
					return false;
				b->order[start + count++] = (uint32_t)piece;
			}
			// The first half lies on s1's side (all of the seg on the larger end's
			// side when the rounded cut point was one of its ends).
			double decisive = piece >= 0 || fabs(s1) > fabs(s2) ? s1 : s2;
			side = decisive > 0 ? WW_SEG_FRONT : WW_SEG_BACK;
		}
		uint32_t** list = side == WW_SEG_FRONT ? &b->scratch : &b->backs;
		uint32_t* capacity = side == WW_SEG_FRONT ? &b->scratchCapacity : &b->backsCapacity;
		uint32_t* used = side == WW_SEG_FRONT ? &fronts : &backs;
		if (!ww_Grow(b, (void**)list, capacity, (uint64_t)*used + 1, sizeof(uint32_t)))
			return false;
		(*list)[(*used)++] = index;
	}
	memcpy(&b->order[start], b->scratch, (size_t)fronts * sizeof(uint32_t));
	memcpy(&b->order[start + fronts], b->backs, (size_t)backs * sizeof(uint32_t));
	*frontCount = fronts;
	*backCount = backs;
	return true;
}

// ---- the tree ----

static void ww_RunBox(const ww_Builder* b, uint32_t start, uint32_t count, int32_t box[4])
{
	int32_t top = INT32_MIN, bottom = INT32_MAX, left = INT32_MAX, right = INT32_MIN;
	for (uint32_t i = 0; i < count; i++)
	{
		const wwNodeSeg* seg = &b->segs[b->order[start + i]];
		const wwNodeVertex* ends[2] = { &b->out->vertices[seg->v1], &b->out->vertices[seg->v2] };
		for (int e = 0; e < 2; e++)
		{
			top = ends[e]->y > top ? ends[e]->y : top;
			bottom = ends[e]->y < bottom ? ends[e]->y : bottom;
			left = ends[e]->x < left ? ends[e]->x : left;
			right = ends[e]->x > right ? ends[e]->x : right;
		}
	}
	box[0] = top;
	box[1] = bottom;
	box[2] = left;
	box[3] = right;
}

static bool ww_PushTask(ww_Builder* b, uint32_t start, uint32_t count, int32_t parent, int32_t slot)
{
	if (!ww_Grow(b, (void**)&b->tasks, &b->taskCapacity, (uint64_t)b->taskCount + 1, sizeof(ww_Task)))
		return false;
	ww_Task task = { start, count, parent, slot };
	b->tasks[b->taskCount++] = task;
	return true;
}

// Node ends (int16 in NODES): a direction longer than int16 is halved until it fits.
static void ww_StoreLine(wwNodeNode* node, const ww_Part* p)
{
	double dx = p->dx, dy = p->dy;
	while (fabs(dx) > WW_NODES_MAX_COORD || fabs(dy) > WW_NODES_MAX_COORD)
	{
		dx = floor(dx / 2.0 + 0.5);
		dy = floor(dy / 2.0 + 0.5);
	}
	node->x = (int32_t)p->x;
	node->y = (int32_t)p->y;
	node->dx = (int32_t)dx;
	node->dy = (int32_t)dy;
}

static bool ww_EmitSubsector(ww_Builder* b, const ww_Task* task, uint32_t* child)
{
	wwNodeBuild* out = b->out;
	if (out->subsectorCount >= WW_NODES_MAX_INDEX || (uint64_t)out->segCount + task->count > WW_NODES_MAX_INDEX)
	{
		ww_Fail(b, WW_NODES_TOO_MANY,
			"the map needs more than 32767 subsectors or segs, more than Doom's NODES and SSECTORS can index", NULL, 0, NULL);
		return false;
	}
	if (!ww_Grow(
			b, (void**)&out->subsectors, &b->subsectorCapacity, (uint64_t)out->subsectorCount + 1, sizeof(wwNodeSubsector)) ||
		!ww_Grow(b, (void**)&out->segs, &b->segCapacityOut, (uint64_t)out->segCount + task->count, sizeof(wwNodeSeg)))
		return false;
	wwNodeSubsector* sub = &out->subsectors[out->subsectorCount];
	sub->firstSeg = (int32_t)out->segCount;
	sub->segCount = (int32_t)task->count;
	for (uint32_t i = 0; i < task->count; i++)
		out->segs[out->segCount++] = b->segs[b->order[task->start + i]];
	*child = out->subsectorCount++ | WW_NODES_SUBSECTOR_BIT;
	return true;
}

static bool ww_BuildTree(ww_Builder* b)
{
	wwNodeBuild* out = b->out;
	if (!ww_Grow(b, (void**)&b->order, &b->orderCapacity, b->segCount, sizeof(uint32_t)))
		return false;
	for (uint32_t i = 0; i < b->segCount; i++)
		b->order[i] = i;
	if (!ww_PushTask(b, 0, b->segCount, -1, 0))
		return false;
	while (b->taskCount > 0)
	{
		ww_Task task = b->tasks[--b->taskCount];
		if (out->work > b->def->workBudget)
		{
			ww_Fail(b, WW_NODES_TOO_COMPLEX,
				"the node builder ran out of its work budget (the map is too complex or degenerate); work done: ", "",
				(int64_t)out->work, " seg classifications");
			return false;
		}
		int32_t box[4];
		ww_RunBox(b, task.start, task.count, box);
		int64_t choice = ww_ChoosePartition(b, task.start, task.count);
		if (choice == -2)
		{
			ww_Fail(b, WW_NODES_TOO_COMPLEX,
				"the node builder ran out of its work budget (the map is too complex or degenerate); work done: ", "",
				(int64_t)out->work, " seg classifications");
			return false;
		}
		uint32_t frontCount = task.count, backCount = 0;
		ww_Part p;
		if (choice >= 0)
		{
			p = ww_PartOf(b, &b->segs[b->order[task.start + (uint32_t)choice]]);
			if (!ww_Partition(b, &p, task.start, task.count, &frontCount, &backCount))
				return false;
		}
		uint32_t child;
		// No divider, or one whose cuts all rounded onto seg ends: a subsector.
		if (frontCount == 0 || backCount == 0)
		{
			task.count = frontCount + backCount;
			if (!ww_EmitSubsector(b, &task, &child))
				return false;
		}
		else
		{
			if (out->nodeCount >= WW_NODES_MAX_INDEX)
			{
				ww_Fail(
					b, WW_NODES_TOO_MANY, "the map needs more than 32767 nodes, more than Doom's NODES can index", NULL, 0, NULL);
				return false;
			}
			if (!ww_Grow(b, (void**)&out->nodes, &b->nodeCapacity, (uint64_t)out->nodeCount + 1, sizeof(wwNodeNode)))
				return false;
			uint32_t nodeIndex = out->nodeCount++;
			memset(&out->nodes[nodeIndex], 0, sizeof(wwNodeNode));
			ww_StoreLine(&out->nodes[nodeIndex], &p);
			if (!ww_PushTask(b, task.start, frontCount, (int32_t)nodeIndex, 0) ||
				!ww_PushTask(b, task.start + frontCount, backCount, (int32_t)nodeIndex, 1))
				return false;
			child = nodeIndex;
		}
		if (task.parent >= 0)
		{
			wwNodeNode* parent = &out->nodes[task.parent];
			parent->child[task.slot] = child;
			memcpy(parent->box[task.slot], box, sizeof box);
		}
	}
	// Doom starts at the last node: number them backwards so the root comes last.
	uint32_t n = out->nodeCount;
	for (uint32_t i = 0; i < n / 2; i++)
	{
		wwNodeNode t = out->nodes[i];
		out->nodes[i] = out->nodes[n - 1 - i];
		out->nodes[n - 1 - i] = t;
	}
	for (uint32_t i = 0; i < n; i++)
		for (int c = 0; c < 2; c++)
			if ((out->nodes[i].child[c] & WW_NODES_SUBSECTOR_BIT) == 0)
				out->nodes[i].child[c] = n - 1 - out->nodes[i].child[c];
	return true;
}

// ---- blockmap ----

#define WW_BLOCK_SHIFT 7

typedef struct ww_Blocks
{
	int32_t originX, originY;
	uint32_t columns, rows;
	uint32_t* counts; // per block, then prefix sums
	uint32_t* items;
} ww_Blocks;

// Calls visit(block) for every block whose closed square the line touches.
static void ww_LineBlocks(
	const ww_Blocks* m, wwNodeVertex a, wwNodeVertex c, uint32_t* counts, uint32_t* items, uint32_t* cursor, uint32_t line)
{
	double ax = a.x - m->originX, ay = a.y - m->originY, cx = c.x - m->originX, cy = c.y - m->originY;
	if (ax > cx)
	{
		double t = ax;
		ax = cx;
		cx = t;
		t = ay;
		ay = cy;
		cy = t;
	}
	int32_t firstColumn = (int32_t)floor(ax / 128.0), lastColumn = (int32_t)floor(cx / 128.0);
	for (int32_t column = firstColumn; column <= lastColumn; column++)
	{
		double x0 = column * 128.0 > ax ? column * 128.0 : ax;
		double x1 = (column + 1) * 128.0 < cx ? (column + 1) * 128.0 : cx;
		double y0 = ay, y1 = cy;
		if (cx > ax)
		{
			y0 = ay + (cy - ay) * (x0 - ax) / (cx - ax);
			y1 = ay + (cy - ay) * (x1 - ax) / (cx - ax);
		}
		double low = y0 < y1 ? y0 : y1, high = y0 < y1 ? y1 : y0;
		int32_t firstRow = (int32_t)floor(low / 128.0), lastRow = (int32_t)floor(high / 128.0);
		for (int32_t row = firstRow; row <= lastRow; row++)
		{
			if (column < 0 || row < 0 || column >= (int32_t)m->columns || row >= (int32_t)m->rows)
				continue;
			uint32_t block = (uint32_t)row * m->columns + (uint32_t)column;
			if (items == NULL)
				counts[block]++;
			else
				items[cursor[block]++] = line;
		}
	}
}

static bool ww_BuildBlockmap(ww_Builder* b)
{
	const wwNodesDef* def = b->def;
	int32_t minX = INT32_MAX, minY = INT32_MAX, maxX = INT32_MIN, maxY = INT32_MIN;
	for (uint32_t i = 0; i < def->vertexCount; i++)
	{
		minX = def->vertices[i].x < minX ? def->vertices[i].x : minX;
		minY = def->vertices[i].y < minY ? def->vertices[i].y : minY;
		maxX = def->vertices[i].x > maxX ? def->vertices[i].x : maxX;
		maxY = def->vertices[i].y > maxY ? def->vertices[i].y : maxY;
	}
	ww_Blocks m;
	m.originX = minX - 8 < -32768 ? -32768 : minX - 8;
	m.originY = minY - 8 < -32768 ? -32768 : minY - 8;
	m.columns = (uint32_t)((maxX - m.originX) >> WW_BLOCK_SHIFT) + 1;
	m.rows = (uint32_t)((maxY - m.originY) >> WW_BLOCK_SHIFT) + 1;
	uint32_t blocks = m.columns * m.rows;
	uint32_t* counts = ww_Alloc(b->context, ((size_t)blocks + 1) * sizeof(uint32_t));
	uint32_t* cursor = ww_Alloc(b->context, ((size_t)blocks + 1) * sizeof(uint32_t));
	uint32_t* hash = ww_Alloc(b->context, (size_t)blocks * 2 * sizeof(uint32_t));
	uint32_t* items = NULL;
	bool ok = false;
	if (counts == NULL || cursor == NULL || hash == NULL)
		goto done;
	memset(counts, 0, ((size_t)blocks + 1) * sizeof(uint32_t));
	for (uint32_t i = 0; i < def->lineCount; i++)
		ww_LineBlocks(&m, def->vertices[def->lines[i].v1], def->vertices[def->lines[i].v2], counts, NULL, NULL, i);
	// Prefix sums: counts[k] becomes the first item of block k.
	uint64_t total = 0;
	for (uint32_t k = 0; k <= blocks; k++)
	{
		uint32_t c = counts[k];
		counts[k] = (uint32_t)total;
		total += c;
	}
	if (total > 0x3fffffffu)
		goto done;
	items = ww_Alloc(b->context, ((size_t)total + 1) * sizeof(uint32_t));
	if (items == NULL)
		goto done;
	memcpy(cursor, counts, ((size_t)blocks + 1) * sizeof(uint32_t));
	for (uint32_t i = 0; i < def->lineCount; i++)
		ww_LineBlocks(&m, def->vertices[def->lines[i].v1], def->vertices[def->lines[i].v2], counts, items, cursor, i);

	// Lump: 4 header words, an offset per block, then the lists "0, lines..., -1".
	// Blocks with the same list share it (most share the empty one).
	// The table: the largest power of two within the blocks * 2 words of `hash`, so
	// always more slots than blocks.
	uint32_t hashCapacity = 1;
	while ((uint64_t)hashCapacity * 2 <= (uint64_t)blocks * 2)
		hashCapacity *= 2;
	uint32_t* table = hash;
	memset(table, 0, (size_t)hashCapacity * sizeof(uint32_t));
	uint64_t words = 4 + (uint64_t)blocks;
	uint32_t* listOffset = cursor; // reused: the word offset of block k's list
	for (uint32_t k = 0; k < blocks; k++)
	{
		uint32_t first = counts[k], n = counts[k + 1] - counts[k];
		uint32_t h = 2166136261u ^ n;
		for (uint32_t j = 0; j < n; j++)
			h = (h ^ items[first + j]) * 16777619u;
		uint32_t slot = h & (hashCapacity - 1);
		uint32_t found = UINT32_MAX;
		for (uint32_t probes = 0; probes < hashCapacity && table[slot] != 0; probes++)
		{
			uint32_t other = table[slot] - 1;
			uint32_t otherFirst = counts[other], otherN = counts[other + 1] - counts[other];
			if (otherN == n && memcmp(&items[first], &items[otherFirst], (size_t)n * sizeof(uint32_t)) == 0)
			{
				found = other;
				break;
			}
			slot = (slot + 1) & (hashCapacity - 1);
		}
		if (found != UINT32_MAX)
		{
			listOffset[k] = listOffset[found];
			continue;
		}
		if (table[slot] == 0)
			table[slot] = k + 1;
		listOffset[k] = (uint32_t)words;
		words += n + 2;
	}
	if (words > 0xffff)
	{
		ww_Fail(b, WW_NODES_TOO_MANY, "the blockmap needs ", "", (int64_t)words,
			" words, more than the 65535 a BLOCKMAP offset can address (the map is too large for the Doom format)");
		goto done;
	}
	b->out->blockmap = ww_Alloc(b->context, (size_t)words * sizeof(uint16_t));
	if (b->out->blockmap == NULL)
		goto done;
	uint16_t* lump = b->out->blockmap;
	lump[0] = (uint16_t)(int16_t)m.originX;
	lump[1] = (uint16_t)(int16_t)m.originY;
	lump[2] = (uint16_t)m.columns;
	lump[3] = (uint16_t)m.rows;
	for (uint32_t k = 0; k < blocks; k++)
	{
		// A shared list is written once per block that uses it: the same words.
		uint32_t at = listOffset[k], first = counts[k], n = counts[k + 1] - counts[k];
		lump[4 + k] = (uint16_t)at;
		lump[at] = 0;
		for (uint32_t j = 0; j < n; j++)
			lump[at + 1 + j] = (uint16_t)items[first + j];
		lump[at + 1 + n] = 0xffff;
	}
	b->out->blockmapWords = (uint32_t)words;
	ok = true;
done:
	if (!ok && !b->failed)
		ww_Fail(b, WW_NODES_OUT_OF_MEMORY, "out of memory building the blockmap", NULL, 0, NULL);
	if (counts != NULL)
		ww_Free(b->context, counts);
	if (cursor != NULL)
		ww_Free(b->context, cursor);
	if (hash != NULL)
		ww_Free(b->context, hash);
	if (items != NULL)
		ww_Free(b->context, items);
	return ok;
}

// ---- input checks and the entry points ----

static bool ww_CheckInput(ww_Builder* b)
{
	const wwNodesDef* def = b->def;
	if (def->vertexCount > WW_NODES_MAX_INDEX || def->lineCount > WW_NODES_MAX_INDEX)
	{
		ww_Fail(b, WW_NODES_TOO_MANY, "the map has more than 32767 vertices or linedefs, more than the Doom format indexes", NULL,
			0, NULL);
		return false;
	}
	if (def->sectorCount > WW_NODES_MAX_SECTORS)
	{
		ww_Fail(b, WW_NODES_TOO_MANY, "the map has more than 32767 sectors, more than the Doom format indexes", NULL, 0, NULL);
		return false;
	}
	if (def->vertexCount == 0 || def->lineCount == 0 || (def->vertices == NULL) || (def->lines == NULL))
	{
		ww_Fail(b, WW_NODES_BAD_INPUT, "the map has no vertices or no linedefs", NULL, 0, NULL);
		return false;
	}
	for (uint32_t i = 0; i < def->vertexCount; i++)
	{
		const wwNodeVertex* v = &def->vertices[i];
		if (v->x < -32768 || v->x > WW_NODES_MAX_COORD || v->y < -32768 || v->y > WW_NODES_MAX_COORD)
		{
			ww_Fail(b, WW_NODES_BAD_INPUT, "", "vertex ", i, " is outside Doom's coordinate range -32768..32767");
			return false;
		}
	}
	for (uint32_t i = 0; i < def->lineCount; i++)
	{
		const wwNodeLine* line = &def->lines[i];
		if (line->v1 < 0 || (uint32_t)line->v1 >= def->vertexCount || line->v2 < 0 || (uint32_t)line->v2 >= def->vertexCount)
		{
			ww_Fail(b, WW_NODES_BAD_INPUT, "", "linedef ", i, " refers to a vertex that does not exist");
			return false;
		}
		int32_t sectors[2] = { line->frontSector, line->backSector };
		for (int s = 0; s < 2; s++)
			if (sectors[s] != WW_NODES_NO_SIDE && (sectors[s] < 0 || (uint32_t)sectors[s] >= def->sectorCount))
			{
				ww_Fail(b, WW_NODES_BAD_INPUT, "", "linedef ", i, " has a side in a sector that does not exist");
				return false;
			}
	}
	return true;
}

static void ww_FreeBuilder(ww_Builder* b)
{
	void* arrays[] = { b->vertexHash, b->segs, b->ends, b->order, b->scratch, b->backs, b->tasks };
	for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
		if (arrays[i] != NULL)
			ww_Free(b->context, arrays[i]);
}

wwNodeBuild* wwBuildNodes(wwContext* context, const wwNodesDef* def, wwNodesResult* result)
{
	result->code = WW_NODES_OK;
	result->message[0] = 0;
	ww_Builder b;
	memset(&b, 0, sizeof b);
	b.context = context;
	b.def = def;
	b.result = result;
	if (!ww_CheckInput(&b))
		return NULL;
	b.out = ww_Alloc(context, sizeof(wwNodeBuild));
	if (b.out == NULL)
	{
		ww_Fail(&b, WW_NODES_OUT_OF_MEMORY, "out of memory building nodes", NULL, 0, NULL);
		return NULL;
	}
	memset(b.out, 0, sizeof(wwNodeBuild));
	bool ok = ww_Grow(&b, (void**)&b.out->vertices, &b.vertexCapacity, def->vertexCount + 16, sizeof(wwNodeVertex));
	if (ok)
	{
		memcpy(b.out->vertices, def->vertices, (size_t)def->vertexCount * sizeof(wwNodeVertex));
		b.out->vertexCount = b.out->inputVertexCount = def->vertexCount;
		b.out->rejectBytes = (uint32_t)(((uint64_t)def->sectorCount * def->sectorCount + 7) / 8);
		ok = ww_MakeSegs(&b) && ww_BuildTree(&b) && ww_BuildBlockmap(&b);
	}
	if (ok && b.out->vertexCount > WW_NODES_MAX_INDEX)
	{
		ww_Fail(&b, WW_NODES_TOO_MANY, "", "the map needs this many vertices with the split ones: ", b.out->vertexCount,
			", more than the 32767 SEGS can index");
		ok = false;
	}
	ww_FreeBuilder(&b);
	if (!ok)
	{
		wwDestroyNodeBuild(context, b.out);
		return NULL;
	}
	return b.out;
}

void wwDestroyNodeBuild(wwContext* context, wwNodeBuild* build)
{
	if (build == NULL)
		return;
	void* arrays[] = { build->vertices, build->segs, build->subsectors, build->nodes, build->blockmap };
	for (size_t i = 0; i < sizeof arrays / sizeof arrays[0]; i++)
		if (arrays[i] != NULL)
			ww_Free(context, arrays[i]);
	ww_Free(context, build);
}

uint32_t wwNodeBuild_Locate(const wwNodeBuild* build, double x, double y)
{
	if (build->nodeCount == 0)
		return 0;
	uint32_t node = build->nodeCount - 1;
	for (uint32_t steps = 0; steps <= build->nodeCount; steps++)
	{
		const wwNodeNode* n = &build->nodes[node];
		double value = (double)n->dy * (x - n->x) - (double)n->dx * (y - n->y);
		uint32_t child = n->child[value > 0.0 ? 0 : 1];
		if (child & WW_NODES_SUBSECTOR_BIT)
			return child & ~(uint32_t)WW_NODES_SUBSECTOR_BIT;
		node = child;
	}
	return 0;
}

// ---- WAD lumps (little-endian int16 fields) ----

static const uint32_t ww_lumpRecordBytes[WW_NODES_LUMP_COUNT] = { 4, 12, 4, 28, 2, 1 };

uint32_t wwNodeBuild_LumpSize(const wwNodeBuild* build, int lump)
{
	uint32_t counts[WW_NODES_LUMP_COUNT] = {
		build->vertexCount,
		build->segCount,
		build->subsectorCount,
		build->nodeCount,
		build->blockmapWords,
		build->rejectBytes,
	};
	return lump < 0 || lump >= WW_NODES_LUMP_COUNT ? 0 : counts[lump] * ww_lumpRecordBytes[lump];
}

static uint8_t* ww_Put16(uint8_t* p, int32_t value)
{
	uint16_t u = (uint16_t)value;
	p[0] = (uint8_t)(u & 0xff);
	p[1] = (uint8_t)(u >> 8);
	return p + 2;
}

void wwNodeBuild_WriteLump(const wwNodeBuild* build, int lump, uint8_t* out)
{
	uint8_t* p = out;
	switch (lump)
	{
		case 0:
			for (uint32_t i = 0; i < build->vertexCount; i++)
				p = ww_Put16(ww_Put16(p, build->vertices[i].x), build->vertices[i].y);
			break;
		case 1:
			for (uint32_t i = 0; i < build->segCount; i++)
			{
				const wwNodeSeg* s = &build->segs[i];
				p = ww_Put16(ww_Put16(ww_Put16(p, s->v1), s->v2), s->angle);
				p = ww_Put16(ww_Put16(ww_Put16(p, s->line), s->side), s->offset);
			}
			break;
		case 2:
			for (uint32_t i = 0; i < build->subsectorCount; i++)
				p = ww_Put16(ww_Put16(p, build->subsectors[i].segCount), build->subsectors[i].firstSeg);
			break;
		case 3:
			for (uint32_t i = 0; i < build->nodeCount; i++)
			{
				const wwNodeNode* n = &build->nodes[i];
				p = ww_Put16(ww_Put16(ww_Put16(ww_Put16(p, n->x), n->y), n->dx), n->dy);
				for (int c = 0; c < 2; c++)
					for (int k = 0; k < 4; k++)
						p = ww_Put16(p, n->box[c][k]);
				p = ww_Put16(ww_Put16(p, (int32_t)n->child[0]), (int32_t)n->child[1]);
			}
			break;
		case 4:
			for (uint32_t i = 0; i < build->blockmapWords; i++)
				p = ww_Put16(p, build->blockmap[i]);
			break;
		case 5:
			memset(out, 0, build->rejectBytes);
			break;
		default:
			break;
	}
}
