// World parts: state a subsystem (sector movers, script threads, character bodies) adds
// to a world without the world knowing its layout.
//
// A part's whole state is one pointer, w->parts[id], which the part allocates when it is
// first used (NULL: not in use). Its vtable, registered in ww_worldParts (world.c), says
// how that state enters the world's snapshot, hash and tick:
// - snapshot: a section tagged with the part's tag, written after the core records,
//   only when snapshotSize is non-zero. A restore loads every part's section into a new
//   state first (a snapshot with no section for a part loads it as not in use), and
//   installs them all only when the core records and every part accepted theirs, so a
//   refused snapshot changes nothing;
// - hash: fed after the core's fields, in table order; a part not in use must feed
//   nothing, so every hash pinned before the part existed stays;
// - tick: beforeUnits runs before paths and movement (a mover changes the heights the
//   units and the player see this tick), afterUnits after the units and the player
//   (scripts see the sectors they entered this tick), both in table order.
#pragma once

#include "world_core.h"

#include <string.h>

#define WW_TAG(a, b, c, d) ((uint32_t)(a) | (uint32_t)(b) << 8 | (uint32_t)(c) << 16 | (uint32_t)(d) << 24)

typedef struct wwWorldPart
{
	uint32_t tag; // names its snapshot section, e.g. WW_TAG('M', 'O', 'V', 'R'); unique
	// Bytes of its snapshot section; 0: nothing to save (no section).
	size_t (*snapshotSize)(const wwWorld* w);
	// Writes exactly snapshotSize(w) bytes (out is 8-byte aligned).
	void (*snapshotWrite)(const wwWorld* w, uint8_t* out);
	// A new state from a section (bytes may be unaligned: read through memcpy), checked
	// against the world's restored scalars (units, groups). size 0: the snapshot had no
	// section, return NULL with *error WW_RESTORE_OK. Must not change w. On failure
	// return NULL and set *error (WW_RESTORE_BAD_VALUE, WW_RESTORE_OUT_OF_MEMORY).
	void* (*snapshotLoad)(
		const wwWorld* w, const wwWorldScalars* restored, const uint8_t* bytes, size_t size, wwRestoreError* error);
	// Feeds the hash with ww_H / ww_HI / ww_HF below; nothing when not in use.
	uint64_t (*hash)(const wwWorld* w, uint64_t h);
	void (*beforeUnits)(wwWorld* w, const wwLevel* level); // may be NULL
	void (*afterUnits)(wwWorld* w, const wwLevel* level); // may be NULL
	// Frees a state (w->parts[id] or one snapshotLoad made); NULL is ignored.
	void (*free)(wwContext* context, void* state);
} wwWorldPart;

// NULL entries are parts not built yet.
extern const wwWorldPart* const ww_worldParts[WW_PART_COUNT];

// ---- the state hash's words (see docs/core.md): 64-bit FNV-1a over little-endian words ----

#define WW_FNV_OFFSET 0xcbf29ce484222325ull
#define WW_FNV_PRIME 0x100000001b3ull

static inline uint64_t ww_H(uint64_t h, uint64_t v)
{
	for (int i = 0; i < 8; ++i)
	{
		h ^= (uint8_t)(v >> (8 * i));
		h *= WW_FNV_PRIME;
	}
	return h;
}

// Integers by value, sign-extended.
static inline uint64_t ww_HI(uint64_t h, int64_t v)
{
	return ww_H(h, (uint64_t)v);
}

// Doubles by their bits.
static inline uint64_t ww_HF(uint64_t h, double v)
{
	uint64_t bits;
	memcpy(&bits, &v, 8);
	return ww_H(h, bits);
}
