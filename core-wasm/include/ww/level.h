// Wrightwood core: compiled levels (docs/compiled-level.md) and spatial queries.
//
// A level is loaded from the flat binary blob packed by web/src/level/pack.ts. Every
// byte is validated before anything is built; a bad blob yields a wwLoadError with a
// message naming the byte offset. Levels are referred to by wwLevelId handles.
//
// Sector membership (exact semantics):
//  - a sector contains point p when the even-odd rule over ALL of its loops says
//    inside (the number of loop crossings of a ray from p is odd);
//  - when several sectors contain p (overlapping or broken maps), the answer is the
//    one with the smallest absolute area |sum of signed loop areas|, ties going to
//    the lowest sector index; -1 when no sector contains p;
//  - a sector's area is |sum of signed loop areas|, so holes must wind opposite
//    to their outer loop for the area to subtract (Doom-derived data does);
//  - the answer is exact for points off every edge; a point exactly on an edge may
//    be reported in either adjacent sector (or none). Integer and dyadic query points
//    are exact; general doubles are exact except within ~1e-9 map units of an edge.
#pragma once

#include "ww/base.h"
#include "ww/math.h"

/// Maximum number of simultaneously loaded levels per context.
#define WW_MAX_LEVELS 64
/// Upper bound on grid cells of a level's spatial index.
#define WW_MAX_GRID_CELLS (1u << 20)
/// Default grid cells per edge: on a 1681-sector / 17k-edge level this gives ~5 MB
/// and about twice the query rate of 3 cells per edge (bench_locate --synthetic).
#define WW_DEFAULT_CELLS_PER_EDGE 12.0
/// Length of wwLoadResult.message including the terminating NUL.
#define WW_MAX_ERROR_MESSAGE 160
/// Special `sector` arguments of wwLevel_NearestWall.
#define WW_SECTOR_AT_POINT (-1)
#define WW_ALL_SECTORS (-2)
/// Edge flag bit (Doom linedef ML_BLOCKING) that turns a portal into a wall.
#define WW_EDGE_FLAG_BLOCKING 1u

/// Load error codes; values are fixed by docs/compiled-level.md.
typedef enum wwLoadError
{
	WW_LOAD_OK = 0,
	WW_LOAD_TRUNCATED = 1, ///< blob shorter than the header or than totalSize
	WW_LOAD_BAD_MAGIC = 2, ///< first 4 bytes are not "WWLV"
	WW_LOAD_BAD_VERSION = 3, ///< version not 1 or 2, or headerSize != 32
	WW_LOAD_SIZE_MISMATCH = 4, ///< totalSize disagrees with the length or the counts
	WW_LOAD_COUNT_OVER_LIMIT = 5, ///< V, S, L or E over its limit
	WW_LOAD_VALUE_OUT_OF_RANGE = 6, ///< coordinate, height or light out of range
	WW_LOAD_BAD_SECTOR_LOOPS = 7, ///< sector loop range not contiguous / empty / not ending at L
	WW_LOAD_BAD_LOOP_EDGES = 8, ///< loop edge range not contiguous / < 3 edges / not ending at E
	WW_LOAD_BAD_VERTEX_INDEX = 9, ///< edge vertex >= V
	WW_LOAD_BAD_NEIGHBOR = 10, ///< neighbor outside -1..S-1
	WW_LOAD_ZERO_LENGTH_EDGE = 11, ///< edge starts and ends at the same vertex
	WW_LOAD_RESERVED_NOT_ZERO = 12, ///< reserved header field or sector flags not 0
	WW_LOAD_OUT_OF_MEMORY = 13, ///< allocation failed (or level pool full)
	WW_LOAD_INVALID_LEVEL = 14, ///< wwLevel_Patch: the level handle is null or stale
	WW_LOAD_BAD_PATCH_INDEX = 15, ///< wwLevel_Patch: a record names a sector, edge or vertex that does not exist
	WW_LOAD_BAD_SCRIPT = 16, ///< the script section (version 2 blobs) fails its checks (docs/compiled-level.md "Scripts")
} wwLoadError;

/// Handle of a loaded level. Zero is null; a stale handle (destroyed level) is
/// detected by its generation and every query on it fails gracefully.
typedef struct wwLevelId
{
	uint16_t index1; ///< pool slot + 1 (0 = null)
	uint16_t generation; ///< bumped when the slot is reused (1..0x7fff)
} wwLevelId;

static const wwLevelId wwNullLevelId = { 0, 0 };

/// Pack a level id into one u32 (generation << 16 | index1) for JavaScript.
static inline uint32_t wwStoreLevelId(wwLevelId id)
{
	return ((uint32_t)id.generation << 16) | id.index1;
}

static inline wwLevelId wwLoadLevelId(uint32_t x)
{
	wwLevelId id = { (uint16_t)(x & 0xffff), (uint16_t)(x >> 16) };
	return id;
}

/// Definition of a level to load.
typedef struct wwLevelDef
{
	const void* blob; ///< compiled level bytes; any alignment; only read during the call
	size_t size; ///< blob length in bytes
	/// Target ratio of grid cells to edges (default WW_DEFAULT_CELLS_PER_EDGE). More
	/// cells mean more O(1) uniform cells and faster queries but more memory. Clamped
	/// so the grid has at most WW_MAX_GRID_CELLS cells.
	double cellsPerEdge;
} wwLevelDef;

/// Outcome of a load: code, the byte offset of the first bad field, and a message.
typedef struct wwLoadResult
{
	wwLoadError code;
	uint32_t byteOffset;
	char message[WW_MAX_ERROR_MESSAGE]; ///< NUL-terminated UTF-8
} wwLoadResult;

/// Sector-location methods (for benchmarks and cross-checking). All three give the
/// same answer for points off the edges (tested). The ray-crossing test is the
/// default whole-sector test (wwLevel_SectorContains, grid build): it measured
/// 2.2-2.9x faster than the quadrant count in bench_locate.
typedef enum wwLocateMethod
{
	WW_LOCATE_INDEXED = 0, ///< grid index (default, fast)
	WW_LOCATE_BRUTE_CROSSING = 1, ///< every sector, ray-crossing test (Graphics Gems IV divide-free)
	/// every sector, quadrant winding count; even-odd over loops = the sum of the
	/// loop windings is odd (equals "an odd number of loops wind around p" for
	/// simple loops, and agrees with the crossing parity for any loops)
	WW_LOCATE_BRUTE_QUADRANT = 2,
} wwLocateMethod;

/// Index statistics.
typedef struct wwLevelStats
{
	uint32_t sectorCount;
	uint32_t loopCount;
	uint32_t edgeCount;
	uint32_t gridWidth; ///< cells along x
	uint32_t gridHeight; ///< cells along y
	uint32_t cellSize; ///< cell side in map units (an integer)
	uint32_t mixedCells; ///< cells crossed by at least one edge
	uint32_t cellEdgeEntries; ///< total (cell, edge) pairs stored
	uint32_t candidateEntries; ///< total (mixed cell, sector) pairs stored
	size_t heapBytes; ///< bytes held by this level
	int32_t boundsMinX, boundsMinY, boundsMaxX, boundsMaxY; ///< vertex bounds, map units
	uint32_t patchRows; ///< grid rows the last wwLevel_Patch rebuilt (gridHeight when it rebuilt all)
	uint32_t patchFullRebuilds; ///< patches since the load that rebuilt the whole grid
} wwLevelStats;

/// One sector's data as loaded.
typedef struct wwSectorInfo
{
	int32_t floor, ceiling; ///< heights, map units
	uint32_t light; ///< 0..255
	uint32_t loopCount; ///< loops (outer boundaries and holes)
	uint32_t edgeCount; ///< edges over all loops
	int64_t doubleArea; ///< |sum of signed loop areas| * 2, square map units
} wwSectorInfo;

/// Nearest wall query result.
typedef struct wwWallHit
{
	double distance; ///< map units from the query point to `point`
	wwVec2 point; ///< nearest point on the wall, map units
	int32_t edgeIndex; ///< global edge index in blob order
	int32_t sector; ///< sector owning that edge
} wwWallHit;

/// Slide query result.
typedef struct wwSlideResult
{
	wwVec2 position; ///< final circle center, map units
	int32_t sector; ///< sector at the final position (-1 if none)
	int32_t contacts; ///< number of wall push-outs performed
} wwSlideResult;

wwLevelDef wwDefaultLevelDef(void);

/// Validate and load a blob. On failure returns wwNullLevelId and fills `result`
/// (which may be NULL). On success result->code is WW_LOAD_OK.
wwLevelId wwCreateLevel(wwContext* context, const wwLevelDef* def, wwLoadResult* result);

/// Validate a blob without building anything (no allocation).
wwLoadError wwValidateLevelBlob(const void* blob, size_t size, wwLoadResult* result);

/// Destroy a level; null or stale ids are ignored.
void wwDestroyLevel(wwContext* context, wwLevelId id);

bool wwLevel_IsValid(const wwContext* context, wwLevelId id);

/// Number of sectors (0 for an invalid id).
int32_t wwLevel_GetSectorCount(const wwContext* context, wwLevelId id);

/// Sector containing `point` (see semantics above), -1 if none or invalid id.
int32_t wwLevel_SectorAt(const wwContext* context, wwLevelId id, wwVec2 point);

/// Same answer computed by a chosen method; -1 for an unknown method.
int32_t wwLevel_SectorAtMethod(const wwContext* context, wwLevelId id, wwVec2 point, wwLocateMethod method);

/// Batch query: xy holds count (x, y) pairs, out receives count sector indices.
/// Returns the number written (0 for an invalid id).
uint32_t wwLevel_SectorAtBatch(const wwContext* context, wwLevelId id, const double* xy, uint32_t count, int32_t* out);

/// Even-odd containment of `point` in one sector by a brute-force method.
bool wwLevel_SectorContains(const wwContext* context, wwLevelId id, int32_t sector, wwVec2 point, wwLocateMethod method);

/// Nearest wall to `point`. Walls are edges with neighbor -1 or the blocking flag.
/// `sector` >= 0 restricts the search to that sector's walls; -1 (WW_SECTOR_AT_POINT)
/// uses the sector at `point`, or every wall of the level when the point is in no
/// sector; -2 (WW_ALL_SECTORS) searches every wall of the level.
/// Returns false when there is no wall to find (or the id is invalid).
bool wwLevel_NearestWall(const wwContext* context, wwLevelId id, wwVec2 point, int32_t sector, wwWallHit* hit);

/// Move a circle of `radius` map units from `start` by `delta`, keeping its center
/// at least `radius` from every wall of the level and sliding along walls.
/// The motion is split into steps no longer than radius/2 (so it cannot tunnel),
/// at most WW_MAX_SLIDE_STEPS; deterministic. Returns false for an invalid id.
#define WW_MAX_SLIDE_STEPS 256
bool wwLevel_Slide(const wwContext* context, wwLevelId id, wwVec2 start, wwVec2 delta, double radius, wwSlideResult* result);

/// A first-person walker (walk mode): its size and how it falls.
typedef struct wwWalkerDef
{
	double radius; ///< kept this far from walls, map units (default 16)
	double height; ///< cannot enter a space lower than this, map units (default 56)
	double stepHeight; ///< highest floor step it climbs, map units (default 24)
	double gravity; ///< downward acceleration, map units per second squared (default 1225, Doom's)
} wwWalkerDef;

wwWalkerDef wwDefaultWalkerDef(void);

/// The walker's state, kept by the caller between steps (so edits to the level apply at once).
typedef struct wwWalkerState
{
	wwVec2 position; ///< map units
	double feet; ///< height of the feet, map units
	double verticalSpeed; ///< map units per second, up positive
	int32_t sector; ///< sector at position after the step, -1 outside every sector
	bool onGround; ///< feet on the sector floor after the step
	int32_t contacts; ///< wall contacts resolved during the step
} wwWalkerState;

/// Moves the walker by `move` (map units) over `dt` seconds: it slides along walls at
/// arm's length, treats as walls the portals into sectors whose floor is more than a
/// step up or whose ceiling leaves less than its height, steps up onto lower steps,
/// falls with gravity off ledges and is pushed down by low ceilings. A walker outside
/// every sector does not move. Returns false for an invalid id or non-finite input.
bool wwLevel_Walk(const wwContext* context, wwLevelId id, const wwWalkerDef* def, wwWalkerState* state, wwVec2 move, double dt);

/// Index statistics; zeroed for an invalid id.
wwLevelStats wwLevel_GetStats(const wwContext* context, wwLevelId id);

/// The reference point r of the grid cell containing `point` when that cell is
/// crossed by edges (for tests that aim segments p->r through vertices).
/// Returns false for uniform cells, points outside the grid or invalid ids.
bool wwLevel_GetCellReference(const wwContext* context, wwLevelId id, wwVec2 point, wwVec2* reference);

/// Sector data; false for a bad index or invalid id.
bool wwLevel_GetSector(const wwContext* context, wwLevelId id, int32_t sector, wwSectorInfo* info);

/// |sum of signed loop areas| of a sector times two (exact), -1 for a bad index.
int64_t wwLevel_GetSectorDoubleArea(const wwContext* context, wwLevelId id, int32_t sector);

/// New heights and light of one sector (wwLevel_Patch); the blob's sector fields.
typedef struct wwSectorPatch
{
	uint32_t sector; ///< sector index, < S
	int32_t floor, ceiling; ///< map units, |value| <= 2^20
	uint32_t light; ///< 0..255
} wwSectorPatch;

/// New flags of one edge (Doom linedef bits; WW_EDGE_FLAG_BLOCKING makes a portal a wall).
typedef struct wwEdgePatch
{
	uint32_t edge; ///< global edge index in blob order, < E
	uint32_t flags;
} wwEdgePatch;

/// A new position of one vertex; every edge end at that vertex moves with it.
typedef struct wwVertexMove
{
	uint32_t vertex; ///< vertex index, < V
	int32_t x, y; ///< map units, |value| <= 2^20
} wwVertexMove;

/// An in-place update of a loaded level: the blob fields that change without
/// changing its topology (docs/compiled-level.md, "Patches"). Records apply in
/// order (a later record for the same index wins). Any array may be NULL when its
/// count is 0.
typedef struct wwLevelPatch
{
	const wwSectorPatch* sectors;
	uint32_t sectorCount;
	const wwEdgePatch* edges;
	uint32_t edgeCount;
	const wwVertexMove* vertices;
	uint32_t vertexCount;
} wwLevelPatch;

/// Apply `patch` to the level in place, as if the blob with those fields changed had
/// been loaded fresh with the same cellsPerEdge: every query and statistic (but
/// heapBytes, see below) then answers exactly as that fresh level would. Values are validated as the loader
/// does (same codes and messages, the byte offset being the field's offset in the
/// blob); an index out of range is WW_LOAD_BAD_PATCH_INDEX with byteOffset = the
/// record's position in its array. On any error (including out of memory, or
/// geometry a fresh load would reject) the level is left unchanged. Vertex moves
/// rebuild only the grid rows their edges cross, old and new positions, unless the
/// bounds change or many rows are touched (then the whole grid). The level handle
/// stays the same. A patched grid may keep spare room (its arrays up to half as large
/// again as a fresh load's; heapBytes counts it) so later patches write rows in place.
/// A world using the level must be told with
/// wwWorld_SetLevel(world, sameLevel), which rebuilds its portal graph and repaths
/// its moving units. Costs O(records + E) plus the rebuilt rows.
wwLoadError wwLevel_Patch(wwContext* context, wwLevelId id, const wwLevelPatch* patch, wwLoadResult* result);

/// A 64-bit FNV-1a hash of everything a level holds: sectors, loops, edges, bounds and
/// the grid's every cell, record and segment (offsets taken relative to their row, so
/// where a patch put a row does not count; spare capacity does not either). Two levels
/// with the same hash answer every query alike; tests use it to prove a patched level
/// equals a fresh load. 0 for an invalid id.
uint64_t wwLevel_Hash(const wwContext* context, wwLevelId id);
