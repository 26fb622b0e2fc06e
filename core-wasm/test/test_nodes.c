// Node builder: convex subsectors, segs on their linedefs, the tree finds each
// sector's points, the blockmap lists every line crossing a block, hostile input.
#include "ww/nodes.h"

#include "test_macros.h"

#include <stdlib.h>
#include <string.h>

#define MAX_V 4096
#define MAX_L 4096

typedef struct NodeScene
{
	wwNodeVertex v[MAX_V];
	wwNodeLine l[MAX_L];
	uint32_t vc, lc, sectors;
} NodeScene;

static uint32_t g_seed = 12345;

static int32_t Jitter(int32_t range)
{
	g_seed = g_seed * 1664525u + 1013904223u;
	return range == 0 ? 0 : (int32_t)((g_seed >> 8) % (uint32_t)(2 * range + 1)) - range;
}

static int32_t AddVertex(NodeScene* s, int32_t x, int32_t y)
{
	s->v[s->vc].x = x;
	s->v[s->vc].y = y;
	return (int32_t)s->vc++;
}

static void AddLine(NodeScene* s, int32_t a, int32_t b, int32_t front, int32_t back)
{
	wwNodeLine line = { a, b, front, back };
	s->l[s->lc++] = line;
}

// A columns x rows grid of 256-unit rooms (corners jittered by up to `jitter`, so
// most walls are diagonal) joined by portals; odd rooms hold a void diamond pillar,
// every third room a raised octagonal platform (its own sector).
static void MakeGrid(NodeScene* s, int columns, int rows, int32_t jitter)
{
	memset(s, 0, sizeof *s);
	int32_t corner[17][17];
	for (int j = 0; j <= rows; j++)
		for (int i = 0; i <= columns; i++)
			corner[j][i] = AddVertex(s, i * 256 + Jitter(jitter), j * 256 + Jitter(jitter));
	int32_t room[16][16];
	for (int j = 0; j < rows; j++)
		for (int i = 0; i < columns; i++)
			room[j][i] = (int32_t)s->sectors++;
	// Horizontal walls: (i, j) -> (i + 1, j) has the room below on its right.
	for (int j = 0; j <= rows; j++)
		for (int i = 0; i < columns; i++)
		{
			int32_t below = j > 0 ? room[j - 1][i] : -1, above = j < rows ? room[j][i] : -1;
			if (below >= 0)
				AddLine(s, corner[j][i], corner[j][i + 1], below, above);
			else
				AddLine(s, corner[j][i + 1], corner[j][i], above, -1);
		}
	// Vertical walls: (i, j + 1) -> (i, j) runs down, so the room west of it is on its right.
	for (int i = 0; i <= columns; i++)
		for (int j = 0; j < rows; j++)
		{
			int32_t west = i > 0 ? room[j][i - 1] : -1, east = i < columns ? room[j][i] : -1;
			if (west >= 0)
				AddLine(s, corner[j + 1][i], corner[j][i], west, east);
			else
				AddLine(s, corner[j][i], corner[j + 1][i], east, -1);
		}
	for (int j = 0; j < rows; j++)
		for (int i = 0; i < columns; i++)
		{
			int32_t cx = i * 256 + 128, cy = j * 256 + 128, r = room[j][i];
			if ((i + j) % 2 == 1)
			{
				int32_t d[4] = { AddVertex(s, cx + 40, cy), AddVertex(s, cx, cy + 40), AddVertex(s, cx - 40, cy),
					AddVertex(s, cx, cy - 40) };
				for (int k = 0; k < 4; k++)
					AddLine(s, d[k], d[(k + 1) % 4], r, -1); // counter-clockwise: the room outside, on the right
			}
			else if ((i + 2 * j) % 3 == 0)
			{
				int32_t platform = (int32_t)s->sectors++;
				const int32_t ox[8] = { 48, 34, 0, -34, -48, -34, 0, 34 }, oy[8] = { 0, 34, 48, 34, 0, -34, -48, -34 };
				int32_t o[8];
				for (int k = 0; k < 8; k++)
					o[k] = AddVertex(s, cx + ox[k], cy + oy[k]);
				for (int k = 0; k < 8; k++)
					AddLine(s, o[k], o[(k + 1) % 8], r, platform);
			}
		}
}

static wwContext* NewContext(void)
{
	wwContextDef def = wwDefaultContextDef();
	return wwCreateContext(&def);
}

static wwNodesDef DefOf(const NodeScene* s)
{
	wwNodesDef def = wwDefaultNodesDef();
	def.vertices = s->v;
	def.vertexCount = s->vc;
	def.lines = s->l;
	def.lineCount = s->lc;
	def.sectorCount = s->sectors;
	return def;
}

static double SideOf(wwNodeVertex a, wwNodeVertex b, double x, double y)
{
	// > 0 right of a->b, in map units
	double dx = (double)b.x - a.x, dy = (double)b.y - a.y;
	return (dy * (x - a.x) - dx * (y - a.y)) / sqrt(dx * dx + dy * dy);
}

// The sector whose one-sided boundary (even-odd over the lines it is on one side of)
// holds the point; -1 for the void. `margin` out: distance to the nearest line.
static int32_t SectorOfPoint(const NodeScene* s, double x, double y, double* margin)
{
	*margin = 1e30;
	for (uint32_t i = 0; i < s->lc; i++)
	{
		wwNodeVertex a = s->v[s->l[i].v1], b = s->v[s->l[i].v2];
		double dx = (double)b.x - a.x, dy = (double)b.y - a.y;
		double t = ((x - a.x) * dx + (y - a.y) * dy) / (dx * dx + dy * dy);
		t = t < 0 ? 0 : (t > 1 ? 1 : t);
		double ex = a.x + t * dx - x, ey = a.y + t * dy - y;
		double d = sqrt(ex * ex + ey * ey);
		*margin = d < *margin ? d : *margin;
	}
	for (uint32_t sector = 0; sector < s->sectors; sector++)
	{
		int inside = 0;
		for (uint32_t i = 0; i < s->lc; i++)
		{
			const wwNodeLine* l = &s->l[i];
			if ((l->frontSector == (int32_t)sector) == (l->backSector == (int32_t)sector))
				continue;
			wwNodeVertex a = s->v[l->v1], b = s->v[l->v2];
			if ((a.y > y) != (b.y > y) && x < a.x + (y - a.y) * ((double)b.x - a.x) / ((double)b.y - a.y))
				inside ^= 1;
		}
		if (inside)
			return (int32_t)sector;
	}
	return -1;
}

static int CheckSubsectorsConvex(const wwNodeBuild* build)
{
	for (uint32_t k = 0; k < build->subsectorCount; k++)
	{
		const wwNodeSubsector* sub = &build->subsectors[k];
		ENSURE(sub->segCount >= 1);
		for (int32_t i = 0; i < sub->segCount; i++)
		{
			const wwNodeSeg* a = &build->segs[sub->firstSeg + i];
			wwNodeVertex a1 = build->vertices[a->v1], a2 = build->vertices[a->v2];
			for (int32_t j = 0; j < sub->segCount; j++)
			{
				const wwNodeSeg* c = &build->segs[sub->firstSeg + j];
				wwNodeVertex ends[2] = { build->vertices[c->v1], build->vertices[c->v2] };
				// Every other seg lies on the right of (in front of) this one, up to the
				// rounding of split vertices to whole units.
				for (int e = 0; e < 2; e++)
					ENSURE(SideOf(a1, a2, ends[e].x, ends[e].y) > -1.5);
			}
		}
	}
	return 0;
}

static int CheckSegsOnLines(const NodeScene* s, const wwNodeBuild* build)
{
	double* covered = calloc((size_t)s->lc * 2, sizeof(double));
	ENSURE(covered != NULL);
	for (uint32_t i = 0; i < build->segCount; i++)
	{
		const wwNodeSeg* seg = &build->segs[i];
		ENSURE(seg->line >= 0 && (uint32_t)seg->line < s->lc);
		const wwNodeLine* line = &s->l[seg->line];
		ENSURE_EQ_INT(seg->sector, seg->side == 0 ? line->frontSector : line->backSector);
		wwNodeVertex from = s->v[seg->side == 0 ? line->v1 : line->v2], to = s->v[seg->side == 0 ? line->v2 : line->v1];
		wwNodeVertex a = build->vertices[seg->v1], b = build->vertices[seg->v2];
		double dx = (double)to.x - from.x, dy = (double)to.y - from.y, len = sqrt(dx * dx + dy * dy);
		ENSURE(fabs(SideOf(from, to, a.x, a.y)) <= 0.75);
		ENSURE(fabs(SideOf(from, to, b.x, b.y)) <= 0.75);
		double ta = ((a.x - from.x) * dx + (a.y - from.y) * dy) / len, tb = ((b.x - from.x) * dx + (b.y - from.y) * dy) / len;
		ENSURE(ta >= -0.75 && tb <= len + 0.75 && tb > ta); // within the line, running its way
		ENSURE(abs(seg->offset - (int32_t)floor(ta + 0.5)) <= 1);
		covered[seg->line * 2 + seg->side] += tb - ta;
	}
	// Together the segs of a side cover all of it, once.
	for (uint32_t i = 0; i < s->lc; i++)
	{
		wwNodeVertex a = s->v[s->l[i].v1], b = s->v[s->l[i].v2];
		double len = sqrt(((double)b.x - a.x) * ((double)b.x - a.x) + ((double)b.y - a.y) * ((double)b.y - a.y));
		ENSURE_NEAR(covered[i * 2], s->l[i].frontSector >= 0 ? len : 0.0, 1.0);
		ENSURE_NEAR(covered[i * 2 + 1], s->l[i].backSector >= 0 ? len : 0.0, 1.0);
	}
	free(covered);
	return 0;
}

static int CheckLocate(const NodeScene* s, const wwNodeBuild* build, int step)
{
	int32_t minX = INT32_MAX, minY = INT32_MAX, maxX = INT32_MIN, maxY = INT32_MIN;
	for (uint32_t i = 0; i < s->vc; i++)
	{
		minX = s->v[i].x < minX ? s->v[i].x : minX;
		maxX = s->v[i].x > maxX ? s->v[i].x : maxX;
		minY = s->v[i].y < minY ? s->v[i].y : minY;
		maxY = s->v[i].y > maxY ? s->v[i].y : maxY;
	}
	int located = 0;
	for (int32_t y = minY + 1; y < maxY; y += step)
		for (int32_t x = minX + 1; x < maxX; x += step)
		{
			double px = x + 0.25, py = y + 0.125, margin;
			int32_t sector = SectorOfPoint(s, px, py, &margin);
			if (sector < 0 || margin < 2.0)
				continue;
			uint32_t sub = wwNodeBuild_Locate(build, px, py);
			ENSURE(sub < build->subsectorCount);
			ENSURE_EQ_INT(build->segs[build->subsectors[sub].firstSeg].sector, sector);
			located++;
		}
	ENSURE(located > 50);
	return 0;
}

static bool LineTouchesBox(wwNodeVertex a, wwNodeVertex b, double x0, double y0, double x1, double y1)
{
	// Liang-Barsky clip of the segment to the open box (shrunk a hair: interior crossings only).
	double eps = 1e-6, t0 = 0, t1 = 1, dx = (double)b.x - a.x, dy = (double)b.y - a.y;
	double p[4] = { -dx, dx, -dy, dy }, q[4] = { a.x - (x0 + eps), (x1 - eps) - a.x, a.y - (y0 + eps), (y1 - eps) - a.y };
	for (int i = 0; i < 4; i++)
	{
		if (p[i] == 0)
		{
			if (q[i] < 0)
				return false;
			continue;
		}
		double r = q[i] / p[i];
		if (p[i] < 0)
			t0 = r > t0 ? r : t0;
		else
			t1 = r < t1 ? r : t1;
	}
	return t0 <= t1;
}

static int CheckBlockmap(const NodeScene* s, const wwNodeBuild* build)
{
	const uint16_t* m = build->blockmap;
	int32_t ox = (int16_t)m[0], oy = (int16_t)m[1];
	uint32_t columns = m[2], rows = m[3];
	ENSURE(build->blockmapWords >= 4 + columns * rows);
	for (uint32_t i = 0; i < s->vc; i++)
		ENSURE(s->v[i].x >= ox && s->v[i].y >= oy && s->v[i].x < ox + 128 * (int32_t)columns &&
			s->v[i].y < oy + 128 * (int32_t)rows);
	for (uint32_t row = 0; row < rows; row++)
		for (uint32_t column = 0; column < columns; column++)
		{
			uint32_t at = m[4 + row * columns + column];
			ENSURE(at >= 4 + columns * rows && at < build->blockmapWords);
			ENSURE_EQ_INT(m[at], 0); // vanilla's list start marker
			uint32_t end = at + 1;
			while (end < build->blockmapWords && m[end] != 0xffff)
				end++;
			ENSURE(end < build->blockmapWords);
			double x0 = ox + 128.0 * column, y0 = oy + 128.0 * row;
			for (uint32_t line = 0; line < s->lc; line++)
			{
				bool crosses = LineTouchesBox(s->v[s->l[line].v1], s->v[s->l[line].v2], x0, y0, x0 + 128, y0 + 128);
				bool listed = false;
				for (uint32_t k = at + 1; k < end; k++)
					listed = listed || m[k] == line;
				if (crosses)
					ENSURE(listed);
			}
		}
	return 0;
}

static int CheckScene(const NodeScene* s, int step)
{
	wwContext* context = NewContext();
	ENSURE(context != NULL);
	wwNodesDef def = DefOf(s);
	wwNodesResult result;
	wwNodeBuild* build = wwBuildNodes(context, &def, &result);
	if (build == NULL)
		printf("%s\n", result.message);
	ENSURE(build != NULL);
	ENSURE(build->nodeCount + 1 == build->subsectorCount);
	ENSURE(CheckSubsectorsConvex(build) == 0);
	ENSURE(CheckSegsOnLines(s, build) == 0);
	ENSURE(CheckLocate(s, build, step) == 0);
	ENSURE(CheckBlockmap(s, build) == 0);
	ENSURE_EQ_INT(build->rejectBytes, (s->sectors * s->sectors + 7) / 8);
	wwDestroyNodeBuild(context, build);
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1); // the context itself
	wwDestroyContext(context);
	return 0;
}

static int TestErrors(void)
{
	wwContext* context = NewContext();
	static NodeScene s;
	MakeGrid(&s, 2, 2, 0);
	wwNodesDef def = DefOf(&s);
	wwNodesResult result;
	s.l[3].v2 = 9999;
	ENSURE(wwBuildNodes(context, &def, &result) == NULL);
	ENSURE_EQ_INT(result.code, WW_NODES_BAD_INPUT);
	ENSURE(strstr(result.message, "linedef 3") != NULL);
	MakeGrid(&s, 2, 2, 0);
	s.v[2].x = 40000;
	ENSURE(wwBuildNodes(context, &def, &result) == NULL);
	ENSURE(strstr(result.message, "vertex 2 is outside") != NULL);
	MakeGrid(&s, 2, 2, 0);
	s.l[0].frontSector = 77;
	ENSURE(wwBuildNodes(context, &def, &result) == NULL);
	ENSURE(strstr(result.message, "sector that does not exist") != NULL);
	def.lineCount = 0;
	ENSURE(wwBuildNodes(context, &def, &result) == NULL);
	// A tiny work budget: a clear refusal, never a trap or a half-built tree.
	MakeGrid(&s, 6, 6, 60);
	def = DefOf(&s);
	def.workBudget = 1000;
	ENSURE(wwBuildNodes(context, &def, &result) == NULL);
	ENSURE_EQ_INT(result.code, WW_NODES_TOO_COMPLEX);
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1); // the context itself
	wwDestroyContext(context);
	return 0;
}

// Hostile: crossing lines in a heap, collinear overlaps, lines with no sides,
// a sector on both sides. The builder must finish with a tree or an error.
static int TestLineSoup(void)
{
	wwContext* context = NewContext();
	static NodeScene s;
	memset(&s, 0, sizeof s);
	s.sectors = 5;
	for (int i = 0; i < 600; i++)
		AddVertex(&s, Jitter(2000), Jitter(2000));
	for (int i = 0; i < 300; i++)
	{
		int32_t front = Jitter(3) + 2, back = Jitter(3) + 1;
		AddLine(&s, (int32_t)(g_seed % 600), (int32_t)((g_seed >> 12) % 600), front > 4 ? -1 : front, back);
		(void)Jitter(1);
	}
	AddLine(&s, 0, 0, 1, -1); // zero length
	wwNodesDef def = DefOf(&s);
	wwNodesResult result;
	wwNodeBuild* build = wwBuildNodes(context, &def, &result);
	ENSURE(build != NULL || result.message[0] != 0);
	if (build != NULL)
	{
		ENSURE(build->nodeCount + 1 == build->subsectorCount);
		for (uint32_t i = 0; i < 100; i++)
			ENSURE(wwNodeBuild_Locate(build, Jitter(2000), Jitter(2000)) < build->subsectorCount);
	}
	wwDestroyNodeBuild(context, build);
	ENSURE_EQ_INT(wwContext_GetMemoryStats(context).allocationCount, 1); // the context itself
	wwDestroyContext(context);
	return 0;
}

int test_nodes(void)
{
	static NodeScene s;
	MakeGrid(&s, 3, 2, 0); // axis-aligned rooms, pillars and platforms
	ENSURE(CheckScene(&s, 8) == 0);
	MakeGrid(&s, 8, 8, 70); // diagonal walls everywhere: many splits
	ENSURE(CheckScene(&s, 24) == 0);
	ENSURE(TestErrors() == 0);
	ENSURE(TestLineSoup() == 0);
	// The lumps have Doom's record sizes.
	wwContext* context = NewContext();
	MakeGrid(&s, 2, 2, 30);
	wwNodesDef def = DefOf(&s);
	wwNodesResult result;
	wwNodeBuild* build = wwBuildNodes(context, &def, &result);
	ENSURE(build != NULL);
	ENSURE_EQ_INT(wwNodeBuild_LumpSize(build, 1), build->segCount * 12);
	ENSURE_EQ_INT(wwNodeBuild_LumpSize(build, 3), build->nodeCount * 28);
	uint8_t* bytes = malloc(wwNodeBuild_LumpSize(build, 3));
	wwNodeBuild_WriteLump(build, 3, bytes);
	const wwNodeNode* root = &build->nodes[build->nodeCount - 1];
	uint32_t at = (build->nodeCount - 1) * 28;
	ENSURE_EQ_INT((int16_t)(bytes[at] | bytes[at + 1] << 8), root->x);
	ENSURE_EQ_INT((uint16_t)(bytes[at + 24] | bytes[at + 25] << 8), root->child[0]);
	free(bytes);
	wwDestroyNodeBuild(context, build);
	wwDestroyContext(context);
	return 0;
}
