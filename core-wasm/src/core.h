// Private core declarations: context, allocation helpers, level representation.
#pragma once

#include "ww/base.h"
#include "ww/level.h"

#include <string.h>

// ---- context and memory (base.c) ----

typedef struct wwLevel wwLevel;

typedef struct wwLevelSlot
{
	wwLevel* level; // NULL when free
	uint16_t generation; // current generation of this slot (1..0x7fff)
} wwLevelSlot;

struct wwContext
{
	wwHooks hooks;
	size_t memoryLimit;
	size_t bytesInUse;
	size_t bytesPeak;
	uint32_t allocationCount;
	wwLevelSlot slots[WW_MAX_LEVELS];
	struct wwWorld* worlds[16]; // WW_MAX_WORLDS (include/ww/world.h); NULL when free
	uint16_t worldGenerations[16];
};

// world.c: destroy every world of a context (wwDestroyContext).
void ww_DestroyAllWorlds(wwContext* context);

// Allocate through the host hook with a size header so the context can count bytes.
void* ww_Alloc(wwContext* context, size_t size);
void ww_Free(wwContext* context, void* memory);
void ww_Log(const wwContext* context, const char* message);
void ww_Abort(const wwContext* context, const char* message);

#define WW_ASSERT(context, condition)                                                                                            \
	do                                                                                                                           \
	{                                                                                                                            \
		if (!(condition))                                                                                                        \
			ww_Abort((context), "assertion failed: " #condition);                                                                \
	} while (0)

// Tiny string builder (the core links no stdio: printf would pull WASI imports).
typedef struct wwStr
{
	char* buffer;
	size_t capacity;
	size_t length;
} wwStr;

void ww_StrAppend(wwStr* s, const char* text);
void ww_StrAppendInt(wwStr* s, int64_t value);

// ---- little-endian reads from unaligned bytes ----

static inline uint32_t ww_ReadU32(const uint8_t* p)
{
	return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) | ((uint32_t)p[3] << 24);
}

static inline int32_t ww_ReadI32(const uint8_t* p)
{
	uint32_t u = ww_ReadU32(p);
	int32_t v;
	memcpy(&v, &u, 4);
	return v;
}

static inline uint16_t ww_ReadU16(const uint8_t* p)
{
	return (uint16_t)(p[0] | (p[1] << 8));
}

// ---- level representation ----

typedef struct wwEdge
{
	int32_t ax, ay, bx, by; // segment, map units
	int32_t sector; // owning sector
	int32_t neighbor; // -1 solid
	uint32_t flags;
	uint32_t isWall; // neighbor == -1 or blocking flag
} wwEdge;

typedef struct wwSector
{
	int32_t floor, ceiling;
	uint32_t light;
	uint32_t firstLoop, loopCount;
	uint32_t firstEdge, edgeCount; // edges of all loops are contiguous
	uint32_t rank; // position in (|area|, index) order: lower rank wins
	int64_t doubleArea; // |sum of signed loop areas| * 2, exact
} wwSector;

typedef struct wwLoop
{
	uint32_t firstEdge, edgeCount;
} wwLoop;

// Mixed cells live in one u32 stream so a query reads one contiguous record:
//
//   header (4 words): refX256, refY256 (reference point r in 1/256 map units, i32),
//                     background sector (i32, -1 none), candidateCount | before << 16
//   per candidate (3 words): sector, segCount | insideAtRef << 16, first index into segEdge
//     then segCount segments (4 words each): a - r and b - r in 1/256 map units (i32),
//     oriented so r lies to the left of a->b.
//
// Candidates are sorted by sector rank (best first); `before` of them outrank the
// background sector. r lies inside the cell and on no edge; coordinates relative to
// r scaled by 256 are exact integers (r has 8 fractional bits, |a - r| < 2^22).
#define WW_MIXED_HEADER_WORDS 4
#define WW_CANDIDATE_WORDS 3
#define WW_SEG_WORDS 4

// cell word: WW_CELL_MIXED bit set -> offset of a mixed record in `stream`;
// otherwise sector + 1 (0 = none)
#define WW_CELL_MIXED 0x80000000u

typedef struct wwGrid
{
	double originX, originY; // lower-left corner of cell (0, 0), map units
	double invCellSize;
	int32_t cellSize; // map units
	int32_t width, height; // cells
	uint32_t* cells;
	uint32_t* stream; // mixed cell records
	uint32_t streamLength; // words
	uint32_t* segEdge; // global edge index of each stored segment
	uint32_t mixedCount;
	uint32_t candidateCount;
	uint32_t segCount;
	// A row is rebuilt on its own by a patch (patch.c), written at the end of the
	// stream and segEdge, and its old place left unused; so rows need not be in
	// order, and streamLength / segCount are write cursors, not totals. A fresh build
	// lays the rows out in order with no gaps and no spare capacity.
	struct wwGridRow* rows; // per row: where its records and segments are
	uint32_t streamCapacity; // words allocated for stream
	uint32_t segCapacity; // entries allocated for segEdge
	uint32_t streamUsed; // words of stream in rows (the rest is gaps)
	uint32_t entryCount; // segments in rows (the (cell, edge) entries)
	double cellsPerEdge; // as loaded, so a patch sizes the grid as a fresh load would
	size_t bytes; // heap bytes of the arrays above (part of the level's heapBytes)
} wwGrid;

typedef struct wwGridRow
{
	uint32_t streamStart, streamLength; // the row's mixed records: stream[start .. start + length)
	uint32_t segStart, segLength; // their segments' edges: segEdge[start .. start + length)
	uint32_t streamRoom, segRoom; // space the row may grow into in place (>= lengths)
} wwGridRow;

struct wwLevel
{
	uint32_t vertexCount, sectorCount, loopCount, edgeCount;
	wwSector* sectors;
	wwLoop* loops;
	wwEdge* edges;
	// The edge ends at each vertex, for vertex moves (patch.c):
	// vertexEnds[vertexEndStart[v] .. vertexEndStart[v + 1]) holds edge << 1 | end,
	// end 0 for the edge's a, 1 for its b.
	uint32_t* vertexEndStart;
	uint32_t* vertexEnds;
	int32_t minX, minY, maxX, maxY; // vertex bounds of all edges (map units)
	wwGrid grid;
	size_t heapBytes;
	uint32_t patchRows; // grid rows rebuilt by the last patch
	uint32_t patchFullRebuilds; // patches that rebuilt the whole grid
	uint8_t* script; // the validated script section (docs/compiled-level.md "Scripts"), NULL: none
	uint32_t scriptSize;
	uint64_t scriptHash; // FNV-1a of the section (a world's scripts restart when it changes)
};

// level.c
const wwLevel* ww_GetLevel(const wwContext* context, wwLevelId id);
// The same level, for the patch functions that change it in place.
wwLevel* ww_GetMutableLevel(wwContext* context, wwLevelId id);
// |sum of signed loop areas| * 2 of a sector from its edges.
int64_t ww_SectorDoubleArea(const wwLevel* level, const wwSector* s);
// Edge bounds of the level into minX .. maxY (all 0 without edges).
void ww_ComputeBounds(const wwLevel* level, int32_t* minX, int32_t* minY, int32_t* maxX, int32_t* maxY);

// grid.c: build the index; returns false on allocation failure.
bool ww_BuildGrid(wwContext* context, wwLevel* level, double cellsPerEdge);
void ww_DestroyGrid(wwContext* context, wwLevel* level);
void* ww_LevelAlloc(wwContext* context, wwLevel* level, size_t size);
// Rows of cells touched by edge e (expanded by the cell margin), clamped to the grid.
void ww_EdgeRowRange(const wwGrid* g, const wwEdge* e, int32_t* j0, int32_t* j1);
// Rebuild the whole grid for the level's current edges (same cellsPerEdge); on
// failure the old grid stays and false is returned.
bool ww_RebuildGrid(wwContext* context, wwLevel* level);
typedef enum wwGridPatchResult
{
	WW_GRID_PATCHED = 0, // the marked rows were rebuilt
	WW_GRID_NEEDS_FULL = 1, // a fresh load would size the grid differently: rebuild it all
	WW_GRID_FAILED = 2, // out of memory or geometry a fresh build rejects too; grid unchanged
} wwGridPatchResult;
// Rebuild the rows j with rowMark[j] != 0 for the level's current edges and ranks,
// given the level bounds (so the grid's size and origin) did not change. The result
// is the grid a fresh load would build, byte for byte.
wwGridPatchResult ww_PatchGrid(wwContext* context, wwLevel* level, const uint8_t* rowMark);
// Feeds the grid to `words` (a hash step) row by row, with offsets relative to each
// row, so a patched grid (rows moved, gaps) hashes like the fresh one.
void ww_HashGrid(const wwGrid* g, uint64_t* h, uint64_t (*words)(uint64_t, const uint32_t*, size_t));

// Sector heights as a world sees them (sector movers, mover.c): floor of sector s at
// v[2s], ceiling at v[2s + 1], for s < count; a NULL wwHeights (or a sector past count)
// means the level's own heights.
typedef struct wwHeights
{
	const double* v;
	uint32_t count;
} wwHeights;

static inline double ww_FloorOf(const wwLevel* level, const wwHeights* heights, int32_t s)
{
	return heights != NULL && (uint32_t)s < heights->count ? heights->v[2 * s] : (double)level->sectors[s].floor;
}

static inline double ww_CeilingOf(const wwLevel* level, const wwHeights* heights, int32_t s)
{
	return heights != NULL && (uint32_t)s < heights->count ? heights->v[2 * s + 1] : (double)level->sectors[s].ceiling;
}

// geometry.c: a body whose size decides which portals are walls for it (NULL: only solid edges).
typedef struct wwBody
{
	double feet; // height of the feet, map units
	double height; // map units
	double stepHeight; // highest step it climbs, map units
	const wwHeights* heights; // the world's sector heights (NULL: the level's)
} wwBody;
bool ww_BlocksBody(const wwLevel* level, const wwEdge* e, const wwBody* body);
// Nearest wall (for `body`) closer than maxDistance to p, scanning only the grid cells
// that the disc touches; false when there is none.
bool ww_NearestWallWithin(const wwLevel* level, wwVec2 p, double maxDistance, const wwBody* body, wwWallHit* hit);
// A circle other bodies keep out of (a unit's hard radius, for the player), map units.
typedef struct wwDisc
{
	double x, y, radius;
} wwDisc;
// The walk step of wwLevel_Walk (valid input), also the world's player's (player.c): the
// horizontal move also slides round `discs` and never ends a sub-step inside one;
// *blocked (when given) is set when a disc cut the move short.
// Heights: the world's sector heights (NULL: the level's).
void ww_Walk(const wwLevel* level, const wwHeights* heights, const wwWalkerDef* def, wwWalkerState* state, wwVec2 move, double dt,
	const wwDisc* discs, uint32_t discCount, bool* blocked);

// locate.c
int32_t ww_LocateIndexed(const wwLevel* level, double x, double y);

int32_t ww_LocateBrute(const wwLevel* level, double x, double y, wwLocateMethod method);
bool ww_CrossingContains(const wwLevel* level, int32_t sector, double x, double y);
bool ww_QuadrantContains(const wwLevel* level, int32_t sector, double x, double y);
// Offset of the mixed record of the cell containing (x, y), or -1 (uniform / outside).
int64_t ww_MixedRecordAt(const wwLevel* level, double x, double y);
