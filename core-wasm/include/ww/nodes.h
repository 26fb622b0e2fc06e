// Wrightwood core: Doom's node builder (SEGS, SSECTORS, NODES, BLOCKMAP, REJECT).
//
// From a map's vertices and linedefs (each with its front and back sector) the
// builder makes what a vanilla Doom engine needs to play it: a BSP tree whose
// leaves are convex subsectors, the segs that bound them (linedef pieces, split
// where a partition line crosses them, at vertices rounded to whole map units as
// VERTEXES holds them), the blockmap and an all-zero reject table.
// docs/doom-export.md describes the splitter heuristic and the lump layouts.
#pragma once

#include "ww/base.h"

/// Most vertices, segs, subsectors and nodes a vanilla map can index (int16).
#define WW_NODES_MAX_INDEX 32767
/// Side marker of a linedef without that side.
#define WW_NODES_NO_SIDE (-1)

/// A map vertex, whole map units (int16 in the WAD: -32768..32767).
typedef struct wwNodeVertex
{
	int32_t x, y;
} wwNodeVertex;

/// A linedef: from vertex v1 to v2; the front side is on the right of v1->v2.
typedef struct wwNodeLine
{
	int32_t v1, v2;
	int32_t frontSector; ///< sector of the front sidedef, WW_NODES_NO_SIDE when none
	int32_t backSector; ///< sector of the back sidedef, WW_NODES_NO_SIDE when none
} wwNodeLine;

/// What to build from. Vertices and lines are the caller's; nothing is kept.
typedef struct wwNodesDef
{
	const wwNodeVertex* vertices;
	uint32_t vertexCount;
	const wwNodeLine* lines;
	uint32_t lineCount;
	/// Sectors the sides refer to (every side sector must be below it); REJECT's size.
	uint32_t sectorCount;
	/// Candidate partition lines tried per node (spread evenly over its segs). Default 32.
	uint32_t candidates;
	/// Cost of one seg split, in units of seg imbalance (|front - back|). Default 8.
	uint32_t splitCost;
	/// Seg classifications allowed in all (bounds the time on hostile input). Default 400 million.
	uint64_t workBudget;
} wwNodesDef;

/// A seg (a linedef piece bounding one subsector), as in SEGS.
typedef struct wwNodeSeg
{
	int32_t v1, v2; ///< vertex indices (into wwNodeBuild.vertices)
	uint16_t angle; ///< binary angle of v1->v2 (0x4000 = 90 degrees counter-clockwise from +x)
	int32_t line; ///< linedef index
	int32_t side; ///< 0 front (runs along the linedef), 1 back (runs against it)
	int32_t offset; ///< map units from the side's start (v1 for the front, v2 for the back)
	int32_t sector; ///< the sector of that side
} wwNodeSeg;

/// A subsector: segs [firstSeg, firstSeg + segCount).
typedef struct wwNodeSubsector
{
	int32_t segCount, firstSeg;
} wwNodeSubsector;

/// Child index with this bit set: a subsector, not a node.
#define WW_NODES_SUBSECTOR_BIT 0x8000

/// A node: the partition line (x, y) + t (dx, dy); child 0 lies on its right (front).
typedef struct wwNodeNode
{
	int32_t x, y, dx, dy;
	int32_t box[2][4]; ///< per child: top, bottom, left, right (map units)
	uint32_t child[2]; ///< node index, or subsector index | WW_NODES_SUBSECTOR_BIT
} wwNodeNode;

/// The builder's output. The root node is the last one (as Doom reads it).
typedef struct wwNodeBuild
{
	wwNodeVertex* vertices; ///< the input vertices, then the split vertices
	uint32_t vertexCount, inputVertexCount;
	wwNodeSeg* segs;
	uint32_t segCount;
	wwNodeSubsector* subsectors;
	uint32_t subsectorCount;
	wwNodeNode* nodes;
	uint32_t nodeCount;
	uint16_t* blockmap; ///< the BLOCKMAP lump as int16 words (header, offsets, lists)
	uint32_t blockmapWords;
	uint32_t rejectBytes; ///< REJECT is this many zero bytes
	uint32_t splits; ///< segs cut in two
	uint64_t work; ///< seg classifications done
} wwNodeBuild;

typedef enum wwNodesError
{
	WW_NODES_OK = 0,
	WW_NODES_BAD_INPUT = 1, ///< an index or coordinate out of range
	WW_NODES_TOO_MANY = 2, ///< more segs, subsectors, nodes or vertices than int16 indexes
	WW_NODES_TOO_COMPLEX = 3, ///< the work budget ran out
	WW_NODES_OUT_OF_MEMORY = 4,
} wwNodesError;

typedef struct wwNodesResult
{
	wwNodesError code;
	char message[256]; ///< what is wrong and where (NUL-terminated)
} wwNodesResult;

wwNodesDef wwDefaultNodesDef(void);

/// Build the nodes; NULL on failure with `result` saying why.
wwNodeBuild* wwBuildNodes(wwContext* context, const wwNodesDef* def, wwNodesResult* result);

void wwDestroyNodeBuild(wwContext* context, wwNodeBuild* build);

/// The subsector a point lies in (the tree walked as Doom's R_PointInSubsector does).
uint32_t wwNodeBuild_Locate(const wwNodeBuild* build, double x, double y);

/// Bytes of the lumps VERTEXES, SEGS, SSECTORS, NODES, BLOCKMAP, REJECT in WAD layout.
uint32_t wwNodeBuild_LumpSize(const wwNodeBuild* build, int lump);

/// Writes lump `lump` (0..5 in the order above) to out (wwNodeBuild_LumpSize bytes).
void wwNodeBuild_WriteLump(const wwNodeBuild* build, int lump, uint8_t* out);

#define WW_NODES_LUMP_COUNT 6
