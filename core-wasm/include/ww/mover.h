// Sector movers: a sector's floor or ceiling moving to a height at a speed (doors, lifts,
// crushers, platforms), stepped on the world's tick before the units.
//
// The level is shared (the editor patches it, hover queries read it), so moved heights are
// world state: the world keeps the current height of every surface a mover has moved, and
// everything the world simulates reads it instead of the level's (the units' step and
// ceiling rules, the portals paths may cross, the player's walking, gravity and ceilings).
// A moved surface keeps its height after its mover stops (a door stays open) until it is
// moved again; wwWorld_SetLevel keeps it for every sector index the new level still has.
//
// A body is under a surface when its centre is in the sector (a unit's located sector, the
// player's). The space it needs is its height (wwUnitDef.height, wwWalkerDef.height).
// A surface closes on a body when the sector's ceiling minus its floor would become less
// than that: a floor rising into a body lifts it first (the player stands on the floor;
// units always do), so closing is the gap, whichever surface moves.
//
// For the script VM: after each wwWorld_Step, wwWorld_GetMoverEvents lists what the movers
// did in that tick (a door reached its height, a door reversed on a unit, a crusher crushed
// the player), in mover creation order. The list is the tick's output, cleared at the start
// of the next step; it is in neither the snapshot nor the hash (a waiting script thread is
// woken from it in the same tick, so nothing waits on it across a snapshot).
#pragma once

#include "world.h"

#ifdef __cplusplus
extern "C"
{
#endif

	/// What a surface does when it would close on a body (see the header comment).
	typedef enum wwMoverMode
	{
		/// A Doom door: goes back to the height it started from (an event
		/// WW_MOVER_EVENT_REVERSED, then WW_MOVER_EVENT_REACHED when it is back there).
		WW_MOVER_REVERSE = 0,
		/// Holds where it is while something is under it, then goes on (an event
		/// WW_MOVER_EVENT_BLOCKED on the first tick it holds).
		WW_MOVER_WAIT = 1,
		/// A crusher: keeps going. Every body it closes on is crushed each tick: a unit's order
		/// is cancelled (it stops, as by wwUnit_Stop, and may be ordered again), the player is
		/// pressed to the floor; each gets an event WW_MOVER_EVENT_CRUSHED per tick.
		WW_MOVER_CRUSH = 2,
	} wwMoverMode;

/// Surfaces of a sector.
#define WW_SURFACE_FLOOR 0u
#define WW_SURFACE_CEILING 1u

/// Fastest a mover may go, map units per second (a Doom turbo door is 16 units a tic: 560).
#define WW_MAX_MOVER_SPEED 65536.0

	/// Start (or retarget) the mover of one surface: it moves from its current height to
	/// targetHeight at speed map units per second (0 < speed <= WW_MAX_MOVER_SPEED,
	/// |targetHeight| <= 2^20) and stops exactly there. The first tick that moves it is the next
	/// wwWorld_Step. A reversing mover goes back to the height this call found it at. False for
	/// a stale world, a sector index the level does not have, a surface not 0 or 1, a value out
	/// of range or out of memory (the world is then unchanged).
	bool wwWorld_MoveSurface(wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface, double targetHeight,
		double speed, wwMoverMode mode);
	/// Stop a moving surface where it is now (an event WW_MOVER_EVENT_STOPPED in the next
	/// step's list). False when it was not moving or the arguments are bad.
	bool wwWorld_StopSurface(wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface);
	/// The surface's height as the world sees it now, map units: the moved height, else the
	/// level's. NaN for a stale world, a bad sector or surface.
	double wwWorld_SurfaceHeight(const wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface);
	/// True while the surface's mover is moving (also while a WAIT mover holds).
	bool wwWorld_SurfaceMoving(const wwContext* context, wwWorldId world, uint32_t sector, uint32_t surface);

	typedef enum wwMoverEventKind
	{
		WW_MOVER_EVENT_REACHED = 0, ///< stopped at its target (a reversed door: back where it began)
		WW_MOVER_EVENT_STOPPED = 1, ///< stopped by wwWorld_StopSurface
		WW_MOVER_EVENT_REVERSED = 2, ///< a REVERSE mover closed on a body and turned back (still moving)
		WW_MOVER_EVENT_BLOCKED = 3, ///< a WAIT mover began to hold for a body (still moving)
		WW_MOVER_EVENT_CRUSHED = 4, ///< a CRUSH mover closed on a body (one event per body per tick)
	} wwMoverEventKind;

	/// One thing a mover did in the last tick. The first three kinds end a script's wait
	/// "until the surface stops" only for REACHED and STOPPED (the others keep moving).
	typedef struct wwMoverEvent
	{
		uint32_t sector;
		uint32_t surface; ///< WW_SURFACE_FLOOR or WW_SURFACE_CEILING
		wwMoverEventKind kind;
		double height; ///< the surface's height after the tick, map units
		wwUnitId unit; ///< REVERSED, BLOCKED, CRUSHED: the first body in the way (a unit); null when it was the player
		bool player; ///< REVERSED, BLOCKED, CRUSHED: the body was the player
	} wwMoverEvent;

	/// The events of the last wwWorld_Step (all of them when capacity allows); returns the
	/// number written. wwWorld_GetMoverEventCount says how many there are.
	uint32_t wwWorld_GetMoverEvents(const wwContext* context, wwWorldId world, wwMoverEvent* out, uint32_t capacity);
	uint32_t wwWorld_GetMoverEventCount(const wwContext* context, wwWorldId world);

	/// A surface some mover has moved: what a view needs to draw it where the world has it.
	typedef struct wwMovedSurface
	{
		uint32_t sector;
		uint32_t surface;
		double height; ///< map units
		bool moving;
	} wwMovedSurface;

	/// Every moved surface, in the order they were first moved; returns the number written.
	/// Surfaces no mover ever touched are the level's and are not listed.
	uint32_t wwWorld_GetMovedSurfaces(const wwContext* context, wwWorldId world, wwMovedSurface* out, uint32_t capacity);

#ifdef __cplusplus
}
#endif
