// Sector light changes: a script (or the host) sets a sector's light level, at once or
// fading over a number of ticks, as Doom's light specials and a level's flickering rooms.
//
// The level's light (wwSectorInfo.light) is the document's. What the world changed is world
// state (in the snapshot and the hash): a lit sector keeps its level until set again, and
// wwWorld_SetLevel keeps it for every sector index the new level still has. Light feeds no
// movement: it is for the views (wwWorld_GetLitSectors) and for scripts that read it.
#pragma once

#include "world.h"

#ifdef __cplusplus
extern "C"
{
#endif

/// Brightest light level (Doom's 0..255).
#define WW_MAX_LIGHT 255.0
/// Longest fade, ticks (an hour at 60 ticks a second).
#define WW_MAX_LIGHT_FADE_TICKS 216000u

	/// Sets the light of a sector to `light` (0..WW_MAX_LIGHT), at once when fadeTicks is 0, else
	/// linearly over fadeTicks ticks from where it is now (the first step that changes it is the
	/// next wwWorld_Step). A new call replaces a fade in progress. False for a stale world, a
	/// sector the level does not have, a value out of range or out of memory (nothing changes).
	bool wwWorld_SetSectorLight(wwContext* context, wwWorldId world, uint32_t sector, double light, uint32_t fadeTicks);
	/// The sector's light as the world has it now: the set or fading level, else the level's.
	/// NaN for a stale world or a bad sector.
	double wwWorld_SectorLight(const wwContext* context, wwWorldId world, uint32_t sector);

	/// A sector whose light the world changed: what a view needs to draw it.
	typedef struct wwLitSector
	{
		uint32_t sector;
		double light; ///< 0..WW_MAX_LIGHT, maybe between two integers while it fades
		bool fading;
	} wwLitSector;

	/// Every sector whose light was set, in the order first set; returns the number written.
	uint32_t wwWorld_GetLitSectors(const wwContext* context, wwWorldId world, wwLitSector* out, uint32_t capacity);

#ifdef __cplusplus
}
#endif
