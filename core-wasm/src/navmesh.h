// The navigation mesh (navmesh.c): every sector of the level, holes included, cut into
// triangles, the triangles joined inside their sector and across the level's portals.
// It is derived from the level (built by wwWorld_SetLevel, rebuilt sector by sector when
// a patch changes a sector's outline), so it is in neither the snapshot nor the hash.
#pragma once

#include "core.h"

#define WW_NAV_NONE 0xffffffffu
// A sector with more edges than this gets no triangles (ear clipping is quadratic): paths
// through it stay straight, as before the mesh.
#define WW_NAV_MAX_SECTOR_EDGES 4096

// One triangle, corners counter-clockwise in map units (level coordinates are integers).
// Side k runs from corner k to corner k + 1.
typedef struct wwNavTri
{
	int32_t x[3], y[3];
	uint32_t next[3]; // triangle across side k; WW_NAV_NONE: a wall (or a portal without a twin side)
	uint32_t edge[3]; // level edge along side k; WW_NAV_NONE: a cut inside the sector
	int32_t sector;
	uint32_t solid; // bit k: corner k is on a wall (a cut between two such corners narrower than a unit is not crossed)
	// Worked out once the triangles are joined, so a search compares them with the diameter squared:
	double cutClear2[3]; // side k, a cut between two wall corners: its length squared; else INFINITY
	double turnClear2[3]; // corner k on a wall, the side opposite it (k + 1) a wall: their distance squared; else INFINITY
} wwNavTri;

// A triangle's A* record, valid while visit == the search's stamp.
typedef struct wwNavNode
{
	double g; // cost to the entry point
	double ex, ey; // entry point: the middle of the side the search came in by
	uint32_t parent;
	uint32_t heapPos;
	uint32_t visit;
	uint32_t closed;
} wwNavNode;

typedef struct wwNavOpen
{
	double f; // g + the straight distance on to the goal
	uint32_t tri;
} wwNavOpen;

// Landmarks (A*, Landmarks and the Triangle inequality: Goldberg and Harrelson, 2005)
// for one body size: per triangle side (tri * 3 + k) its distance to each of
// WW_NAV_LANDMARKS sides, along the middles of the sides crossed as the search measures
// it, through the sides and turns the body fits (on the level's own heights, each way
// taken if either direction is open: movers may open more, so a table only guides a
// search, it never rules a side out). WW_NAV_FAR: not joined to that landmark, or as far as
// that or farther (two bytes a distance: the search's cache misses are most of its time).
#define WW_NAV_LANDMARKS 4
#define WW_NAV_LANDMARK_BODIES 4
#define WW_NAV_FAR 0xffffu

typedef struct wwNavLandmarks
{
	double radius, height, step; // the body it is for
	uint16_t* d; // WW_NAV_LANDMARKS per side, whole map units rounded down; NULL: none worked out
	// Per triangle, the room the body has (path.c, ww_BodyFit): bit k (0..2) side k, bit 3 + k
	// a turn round corner k; NULL: the slot is free.
	uint8_t* fit;
	// Per triangle, bit k: side k is a cut between blocking corners with room for one body
	// but not two abreast (a gap one unit wide); in fit's allocation, after it.
	uint8_t* lane;
	// The lane sides as gates, x0 y0 x1 y1 each (one per cut, seen from its lower triangle):
	// where two ways meet head-on in one lane, units take turns (unit_move.c).
	double* gates;
	uint32_t gateCount;
	uint32_t used; // the mesh's landmarkClock when last used
} wwNavLandmarks;

typedef struct wwNavMesh
{
	uint32_t sectorCount, triCount;
	wwNavTri* tris;
	uint32_t* sectorFirst; // triangles of sector s: tris[sectorFirst[s] .. sectorFirst[s + 1])
	uint64_t* signature; // per sector: the outline its triangles were cut from (reuse on rebuilds)
	uint64_t* linkSignature; // per sector: its edges' neighbours and blocking flags (the joins across them)
	uint8_t* meshed; // per sector: 1 its triangles cover exactly its area; 0 none (too large, or degenerate data)
	uint32_t unlinked; // portal sides (passable edges with a neighbour) that found no twin side
	uint32_t unmeshed; // sectors with meshed == 0
	uint32_t rebuilt; // sectors triangulated by the last build (the rest were kept)
	// A* scratch (path.c): one record per triangle, so a search step touches one cache line
	wwNavNode* node;
	wwNavOpen* heap; // the open triangles, a binary heap on (f, triangle)
	uint32_t stamp;
	uint32_t* sectorMark; // per sector: == corridor when the last portal path crossed it (the first search keeps to those)
	uint32_t corridor;
	uint32_t* corridorList; // the sectors marked, corridorCount of them
	uint32_t corridorCount;
	// Landmark tables, one per body size lately searched for (path.c).
	wwNavLandmarks landmarks[WW_NAV_LANDMARK_BODIES];
	uint32_t landmarkClock; // stamps the tables' last use (the least recently used one is replaced)
	uint32_t gateSlot; // the table ww_NavGates answered from last (tried first)
} wwNavMesh;

// Works out `table`'s distances for the body whose crossings `open` lists: per triangle,
// bit k (0..2) side k may be crossed (either way), bit 3 + k a turn round corner k fits.
// False when out of memory (the table is then empty).
bool ww_NavLandmarks(wwContext* context, const wwNavMesh* mesh, const uint8_t* open, wwNavLandmarks* table);
void ww_NavClearLandmarks(wwContext* context, wwNavMesh* mesh);

// Builds `mesh` for `level`, keeping the triangles of every sector whose outline matches
// `previous` (may be NULL or empty: everything is cut). On failure (out of memory) returns
// false and leaves `mesh` empty; `previous` is never changed (the caller frees it).
bool ww_BuildNavMesh(wwContext* context, wwNavMesh* mesh, const wwNavMesh* previous, const wwLevel* level);
void ww_DestroyNavMesh(wwContext* context, wwNavMesh* mesh);

// Updates `mesh` in place for `level` when only a few sectors changed (their outline, or
// their edges' neighbours or flags) and each keeps its triangle count, as a vertex move
// does: those sectors are cut again and their sides joined again, nothing else is
// touched. Returns false, the mesh unchanged, when a whole build is needed; false after a
// change only when out of memory while joining (the caller then builds it whole).
bool ww_PatchNavMesh(wwContext* context, wwNavMesh* mesh, const wwLevel* level);

// Every sector meshed and every portal side joined: the mesh's connectivity is the level's.
static inline bool ww_NavMeshComplete(const wwNavMesh* mesh)
{
	return mesh->triCount > 0 && mesh->unlinked == 0 && mesh->unmeshed == 0;
}

// The triangle of `sector` containing (x, y), else the one nearest to it; WW_NAV_NONE when
// the sector has no triangles.
uint32_t ww_NavTriangleAt(const wwNavMesh* mesh, int32_t sector, double x, double y);

// Twice the summed area of a sector's triangles (exact: integer corners); -1 for a bad index.
int64_t ww_NavSectorDoubleArea(const wwNavMesh* mesh, int32_t sector);
