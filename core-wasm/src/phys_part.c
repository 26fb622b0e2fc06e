// The bodies world part (WW_PART_BODIES, src/world_part.h): a world's characters live
// in one physics world that steps with the world's tick (after the units) and enters
// the world's snapshot and hash. Not in use (no section, no hash words) until the
// first character is created, so every hash pinned before characters existed stays.
//
// Units playing moves (include/ww/character.h): a character may belong to a unit, which
// carries it each tick before the step, and plays a move of the world's library (the
// host's moves, kept beside the level in w->moveLibrary: not state).
#include "phys_core.h"
#include "world_part.h"
#include "ww/move.h"

#define WW_WORLD_CHARACTERS WW_WORLD_MOVES // characters a world can hold
#define WW_DEF_WORDS 16 // the words of one character definition in the section
#define WW_BINDING_WORDS 7 // the words of one character's unit binding in the section

// A character's unit and the move it plays.
typedef struct wwCharacterUnit
{
	uint32_t unit; // unit slot + 1; 0: none (a character of the host's, or its unit is gone)
	uint32_t generation; // the unit's when bound
	int32_t move; // library index playing, -1 none
	uint32_t startTick; // the world's tick when it was asked to play: t = (tick - startTick - 1) * dt
	double x, y, heading; // the unit's pose the character was last carried to (map units, rad)
} wwCharacterUnit;

typedef struct wwBodiesPart
{
	wwPhysWorld* phys;
	int32_t count;
	wwCharacterDef defs[WW_WORLD_CHARACTERS]; // as created (the state lives in phys)
	wwCharacterUnit units[WW_WORLD_CHARACTERS];
} wwBodiesPart;

typedef struct wwMoveLibrary
{
	int32_t count;
	wwMove* moves[WW_WORLD_MOVES];
	char names[WW_WORLD_MOVES][WW_MOVE_NAME_MAX];
	uint32_t nameLengths[WW_WORLD_MOVES];
} wwMoveLibrary;

void ww_MoveLibraryFree(wwContext* context, void* library)
{
	wwMoveLibrary* l = library;
	if (!l)
		return;
	for (int32_t i = 0; i < l->count; ++i)
		ww_Free(context, l->moves[i]);
	ww_Free(context, l);
}

int32_t ww_FindMove(const wwWorld* w, const char* name, uint32_t length)
{
	const wwMoveLibrary* l = w->moveLibrary;
	for (int32_t i = 0; l && i < l->count; ++i)
	{
		if (l->nameLengths[i] == length && memcmp(l->names[i], name, length) == 0)
			return i;
	}
	return -1;
}

static const wwMove* ww_LibraryMove(const wwWorld* w, int32_t move)
{
	const wwMoveLibrary* l = w->moveLibrary;
	return l && move >= 0 && move < l->count ? l->moves[move] : NULL;
}

static void ww_BodiesFree(wwContext* context, void* state)
{
	wwBodiesPart* part = state;
	if (!part)
		return;
	wwDestroyPhysWorld(part->phys);
	ww_Free(context, part);
}

static wwBodiesPart* ww_NewBodies(wwContext* context, double dt)
{
	wwBodiesPart* part = ww_Alloc(context, sizeof(wwBodiesPart));
	if (!part)
		return NULL;
	memset(part, 0, sizeof(*part));
	wwPhysWorldDef def = wwDefaultPhysWorldDef();
	def.timeStep = dt;
	def.bodyCapacity = WW_WORLD_CHARACTERS * WW_CHARACTER_BODY_COUNT;
	def.jointCapacity = WW_WORLD_CHARACTERS * (WW_CHARACTER_JOINT_COUNT + 1);
	def.contactCapacity = 64 * WW_WORLD_CHARACTERS;
	part->phys = wwCreatePhysWorld(context, &def);
	if (!part->phys)
	{
		ww_Free(context, part);
		return NULL;
	}
	return part;
}

// The definition's fields as words, in a fixed order (doubles by their bits).
static void ww_DefWords(const wwCharacterDef* d, uint64_t* out)
{
	double f[] = { d->position.x, d->position.y, d->position.z, d->facing, d->height, d->mass, d->strength, d->swordMass,
		d->swordLength, d->floorHeight, d->driveHertz, d->driveDampingRatio, d->friction };
	for (int i = 0; i < 13; ++i)
		memcpy(out + i, f + i, 8);
	out[13] = d->twoHanded ? 1u : 0u;
	out[14] = d->balance ? 1u : 0u;
	out[15] = d->group;
}

static bool ww_DefFromWords(const uint64_t* in, wwCharacterDef* d)
{
	double f[13];
	for (int i = 0; i < 13; ++i)
		memcpy(f + i, in + i, 8);
	if (in[13] > 1 || in[14] > 1 || in[15] > 0xffffffffu)
		return false;
	*d = wwDefaultCharacterDef();
	d->position = (wwVec3){ f[0], f[1], f[2] };
	d->facing = f[3];
	d->height = f[4];
	d->mass = f[5];
	d->strength = f[6];
	d->swordMass = f[7];
	d->swordLength = f[8];
	d->floorHeight = f[9];
	d->driveHertz = f[10];
	d->driveDampingRatio = f[11];
	d->friction = f[12];
	d->twoHanded = in[13] != 0;
	d->balance = in[14] != 0;
	d->group = (uint32_t)in[15];
	return true;
}

#define WW_PI 3.14159265358979323846

static void ww_BindingWords(const wwCharacterUnit* b, uint64_t* out)
{
	out[0] = b->unit;
	out[1] = b->generation;
	out[2] = (uint64_t)(int64_t)b->move;
	out[3] = b->startTick;
	memcpy(out + 4, &b->x, 8);
	memcpy(out + 5, &b->y, 8);
	memcpy(out + 6, &b->heading, 8);
}

// A binding read back, checked against the restored units and the world's library.
static bool ww_BindingFromWords(const uint64_t* in, uint32_t unitCount, int32_t moveCount, wwCharacterUnit* b)
{
	int64_t move = (int64_t)in[2];
	if (in[0] > unitCount || in[1] > 0xffffu || move < -1 || move >= moveCount || in[3] > 0xffffffffu)
		return false;
	b->unit = (uint32_t)in[0];
	b->generation = (uint32_t)in[1];
	b->move = (int32_t)move;
	b->startTick = (uint32_t)in[3];
	memcpy(&b->x, in + 4, 8);
	memcpy(&b->y, in + 5, 8);
	memcpy(&b->heading, in + 6, 8);
	return isfinite(b->x) && isfinite(b->y) && isfinite(b->heading) && fabs(b->x) < 1e7 && fabs(b->y) < 1e7 &&
		fabs(b->heading) <= 4.0;
}

static size_t ww_BodiesSnapshotSize(const wwWorld* w)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	if (!part)
		return 0;
	size_t phys = wwPhysWorld_GetSnapshotSize(part->phys);
	return (8 + (size_t)part->count * (WW_DEF_WORDS + WW_BINDING_WORDS) * 8 + phys + 7) & ~(size_t)7;
}

static void ww_BodiesSnapshotWrite(const wwWorld* w, uint8_t* out)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	size_t size = ww_BodiesSnapshotSize(w);
	memset(out, 0, size);
	uint64_t count = (uint64_t)part->count;
	memcpy(out, &count, 8);
	for (int32_t i = 0; i < part->count; ++i)
	{
		uint64_t words[WW_DEF_WORDS + WW_BINDING_WORDS];
		ww_DefWords(part->defs + i, words);
		ww_BindingWords(part->units + i, words + WW_DEF_WORDS);
		memcpy(out + 8 + (size_t)i * sizeof(words), words, sizeof(words));
	}
	size_t at = 8 + (size_t)part->count * (WW_DEF_WORDS + WW_BINDING_WORDS) * 8;
	wwPhysWorld_Snapshot(part->phys, out + at, size - at);
}

// Rebuild the characters from their definitions, then restore their state.
static void* ww_BodiesSnapshotLoad(
	const wwWorld* w, const wwWorldScalars* restored, const uint8_t* bytes, size_t size, wwRestoreError* error)
{
	*error = WW_RESTORE_OK;
	if (size == 0)
		return NULL;
	*error = WW_RESTORE_BAD_VALUE;
	uint64_t count;
	if (size < 8)
		return NULL;
	memcpy(&count, bytes, 8);
	const size_t stride = (WW_DEF_WORDS + WW_BINDING_WORDS) * 8;
	if (count == 0 || count > WW_WORLD_CHARACTERS || size < 8 + count * stride)
		return NULL;
	const wwMoveLibrary* library = w->moveLibrary;
	wwBodiesPart* part = ww_NewBodies(w->context, w->dt);
	if (!part)
	{
		*error = WW_RESTORE_OUT_OF_MEMORY;
		return NULL;
	}
	for (uint64_t i = 0; i < count; ++i)
	{
		uint64_t words[WW_DEF_WORDS + WW_BINDING_WORDS];
		memcpy(words, bytes + 8 + i * stride, sizeof(words));
		if (!ww_DefFromWords(words, part->defs + i) ||
			!ww_BindingFromWords(words + WW_DEF_WORDS, restored->unitCount, library ? library->count : 0, part->units + i) ||
			wwCreateCharacter(part->phys, part->defs + i) < 0)
		{
			ww_BodiesFree(w->context, part);
			return NULL;
		}
		part->count++;
	}
	size_t at = 8 + (size_t)count * stride;
	if (wwPhysWorld_Restore(part->phys, bytes + at, size - at, NULL) != WW_PHYS_RESTORE_OK)
	{
		ww_BodiesFree(w->context, part);
		return NULL;
	}
	*error = WW_RESTORE_OK;
	return part;
}

static uint64_t ww_BodiesHash(const wwWorld* w, uint64_t h)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	if (!part)
		return h;
	h = ww_HI(h, part->count);
	// The units' characters and their moves: only once a unit has one (pinned hashes of
	// characters without units stay).
	for (int32_t i = 0; i < part->count; ++i)
	{
		const wwCharacterUnit* b = part->units + i;
		if (b->unit == 0 && b->move < 0)
			continue;
		h = ww_HI(ww_HI(ww_HI(ww_HI(h, i), b->unit), b->generation), b->move);
		h = ww_HF(ww_HF(ww_HF(ww_HI(h, b->startTick), b->x), b->y), b->heading);
	}
	return ww_H(h, wwPhysWorld_Hash(part->phys));
}

// Each unit's character: carried to where its unit went, on its unit's floor, driven by
// the move it plays (which ends after its duration; the last targets stay).
static void ww_DriveUnitCharacters(wwWorld* w, const wwLevel* level, wwBodiesPart* part)
{
	const double s = 1.0 / WW_MAP_UNITS_PER_METRE;
	const wwHeights* heights = ww_WorldHeights(w);
	for (int32_t i = 0; i < part->count; ++i)
	{
		wwCharacterUnit* b = part->units + i;
		if (b->unit == 0)
			continue;
		const wwUnit* u = b->unit - 1 < w->s.unitCount ? w->units + (b->unit - 1) : NULL;
		if (u == NULL || !u->alive || u->generation != b->generation)
		{
			b->unit = 0; // its unit is gone: the character stays where it stands
			b->move = -1;
			continue;
		}
		double heading = wwAtan2(u->dirY, u->dirX);
		double turn = heading - b->heading;
		turn -= (turn > WW_PI ? 2.0 * WW_PI : 0.0) - (turn < -WW_PI ? 2.0 * WW_PI : 0.0);
		if (u->x != b->x || u->y != b->y || turn != 0.0)
			wwCharacter_Carry(part->phys, i, (u->x - b->x) * s, (u->y - b->y) * s, turn);
		b->x = u->x;
		b->y = u->y;
		b->heading = heading;
		if (level && u->sector >= 0)
			wwCharacter_SetFloorHeight(part->phys, i, ww_FloorOf(level, heights, u->sector) * s);
		const wwMove* move = ww_LibraryMove(w, b->move);
		if (move == NULL)
			continue;
		double t = (double)(w->s.tick - b->startTick - 1) * w->dt;
		wwMove_Apply(move, part->phys, i, part->defs[i].strength, t < move->duration ? t : move->duration);
		if (t >= move->duration)
			b->move = -1;
	}
}

static void ww_BodiesAfterUnits(wwWorld* w, const wwLevel* level)
{
	wwBodiesPart* part = w->parts[WW_PART_BODIES];
	if (!part)
		return;
	ww_DriveUnitCharacters(w, level, part);
	wwPhysWorld_Step(part->phys);
}

const wwWorldPart ww_bodiesPart = {
	.tag = WW_TAG('B', 'O', 'D', 'Y'),
	.snapshotSize = ww_BodiesSnapshotSize,
	.snapshotWrite = ww_BodiesSnapshotWrite,
	.snapshotLoad = ww_BodiesSnapshotLoad,
	.hash = ww_BodiesHash,
	.beforeUnits = NULL,
	.afterUnits = ww_BodiesAfterUnits,
	.free = ww_BodiesFree,
};

static int32_t ww_AddCharacter(wwWorld* w, const wwCharacterDef* def)
{
	wwContext* context = w->context;
	wwBodiesPart* part = w->parts[WW_PART_BODIES];
	bool created = false;
	if (!part)
	{
		part = ww_NewBodies(context, w->dt);
		if (!part)
			return -1;
		created = true;
	}
	int32_t index = part->count < WW_WORLD_CHARACTERS ? wwCreateCharacter(part->phys, def) : -1;
	if (index < 0)
	{
		if (created)
			ww_BodiesFree(context, part);
		return -1;
	}
	part->units[part->count] = (wwCharacterUnit){ 0, 0, -1, 0, 0.0, 0.0, 0.0 };
	part->defs[part->count++] = *def;
	w->parts[WW_PART_BODIES] = part;
	return index;
}

int32_t wwWorld_CreateCharacter(wwContext* context, wwWorldId world, const wwCharacterDef* def)
{
	wwWorld* w = ww_GetWorld(context, world);
	return w && def ? ww_AddCharacter(w, def) : -1;
}

wwPhysWorld* wwWorld_GetPhysics(wwContext* context, wwWorldId world)
{
	wwWorld* w = ww_GetWorld(context, world);
	wwBodiesPart* part = w ? w->parts[WW_PART_BODIES] : NULL;
	return part ? part->phys : NULL;
}

// ---- units playing moves ----

// A move read from its words into a new allocation; NULL when the words are refused or there is no memory.
static wwMove* ww_ReadMove(wwContext* context, const double* words, size_t count)
{
	wwMove* move = ww_Alloc(context, sizeof(wwMove));
	size_t bad;
	if (move && wwMove_Read(move, words, count, &bad) == WW_MOVE_OK)
		return move;
	ww_Free(context, move);
	return NULL;
}

int32_t wwWorld_AddMove(
	wwContext* context, wwWorldId world, const double* words, size_t count, const char* name, size_t nameLength)
{
	wwWorld* w = ww_GetWorld(context, world);
	if (!w || !words || !name || nameLength == 0 || nameLength > WW_MOVE_NAME_MAX ||
		ww_FindMove(w, name, (uint32_t)nameLength) >= 0)
		return -1;
	wwMoveLibrary* l = w->moveLibrary;
	if (!l)
	{
		l = ww_Alloc(context, sizeof(wwMoveLibrary));
		if (!l)
			return -1;
		memset(l, 0, sizeof(*l));
		w->moveLibrary = l;
	}
	if (l->count >= WW_WORLD_MOVES)
		return -1;
	wwMove* move = ww_ReadMove(context, words, count);
	if (!move)
		return -1;
	l->moves[l->count] = move;
	memcpy(l->names[l->count], name, nameLength);
	l->nameLengths[l->count] = (uint32_t)nameLength;
	return l->count++;
}

int32_t wwWorld_SetMove(
	wwContext* context, wwWorldId world, int32_t index, const double* words, size_t count, const char* name, size_t nameLength)
{
	wwWorld* w = ww_GetWorld(context, world);
	wwMoveLibrary* l = w ? w->moveLibrary : NULL;
	if (!l || index < 0 || index >= l->count || !words || !name || nameLength == 0 || nameLength > WW_MOVE_NAME_MAX)
		return -1;
	int32_t named = ww_FindMove(w, name, (uint32_t)nameLength);
	if (named >= 0 && named != index)
		return -1;
	// Read into a new move first: a refused move leaves the library as it was.
	wwMove* move = ww_ReadMove(context, words, count);
	if (!move)
		return -1;
	ww_Free(context, l->moves[index]);
	l->moves[index] = move;
	memcpy(l->names[index], name, nameLength);
	l->nameLengths[index] = (uint32_t)nameLength;
	return index;
}

bool wwWorld_TruncateMoves(wwContext* context, wwWorldId world, int32_t count)
{
	wwWorld* w = ww_GetWorld(context, world);
	wwMoveLibrary* l = w ? w->moveLibrary : NULL;
	if (!w || count < 0 || count > (l ? l->count : 0))
		return false;
	for (int32_t i = count; l && i < l->count; ++i)
		ww_Free(context, l->moves[i]);
	if (l)
		l->count = count;
	// A unit playing a dropped move stops playing it (a snapshot names only moves the library has).
	wwBodiesPart* part = w->parts[WW_PART_BODIES];
	for (int32_t i = 0; part && i < part->count; ++i)
	{
		if (part->units[i].move >= count)
			part->units[i].move = -1;
	}
	return true;
}

// The character of unit `slot` (generation-checked), -1 none.
static int32_t ww_CharacterOfSlot(const wwWorld* w, uint32_t slot)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	for (int32_t i = 0; part && i < part->count; ++i)
	{
		if (part->units[i].unit == slot + 1 && part->units[i].generation == w->units[slot].generation)
			return i;
	}
	return -1;
}

bool wwUnit_PlayMove(wwContext* context, wwUnitId id, int32_t moveIndex)
{
	wwWorld* w;
	wwUnit* u = ww_GetUnit(context, id, &w);
	const wwMove* move = u ? ww_LibraryMove(w, moveIndex) : NULL;
	if (!move || u->player)
		return false;
	uint32_t slot = id.index1 - 1u;
	int32_t character = ww_CharacterOfSlot(w, slot);
	if (character < 0)
	{
		const wwLevel* level = ww_GetLevel(context, w->level);
		const double s = 1.0 / WW_MAP_UNITS_PER_METRE;
		wwCharacterDef def = move->character;
		double floor = level && u->sector >= 0 ? ww_FloorOf(level, ww_WorldHeights(w), u->sector) : 0.0;
		def.position = (wwVec3){ u->x * s, u->y * s, floor * s };
		def.floorHeight = floor * s;
		def.facing = wwAtan2(u->dirY, u->dirX);
		character = ww_AddCharacter(w, &def);
		if (character < 0)
			return false;
		wwBodiesPart* part = w->parts[WW_PART_BODIES];
		part->units[character] = (wwCharacterUnit){ slot + 1, u->generation, -1, 0, u->x, u->y, def.facing };
	}
	wwBodiesPart* part = w->parts[WW_PART_BODIES];
	part->units[character].move = moveIndex;
	part->units[character].startTick = (uint32_t)w->s.tick;
	return true;
}

uint32_t wwWorld_GetUnitCharacters(const wwContext* context, wwWorldId world, wwUnitCharacter* out, uint32_t capacity)
{
	wwWorld* w = ww_GetWorld(context, world);
	const wwBodiesPart* part = w ? w->parts[WW_PART_BODIES] : NULL;
	uint32_t n = 0;
	for (int32_t i = 0; part && i < part->count && n < capacity; ++i)
	{
		const wwCharacterUnit* b = part->units + i;
		const wwUnit* u = b->unit && b->unit - 1 < w->s.unitCount ? w->units + (b->unit - 1) : NULL;
		if (u && u->alive && u->generation == b->generation)
			out[n++] = (wwUnitCharacter){ ww_MakeUnitId(w, b->unit - 1), i, b->move };
	}
	return n;
}

uint32_t ww_UnitHits(const wwWorld* w, uint32_t* attackers, uint32_t* victims, uint32_t capacity)
{
	const wwBodiesPart* part = w->parts[WW_PART_BODIES];
	if (!part)
		return 0;
	int32_t count = 0;
	const wwCharacterHit* hits = wwPhysWorld_GetHits(part->phys, &count);
	uint32_t n = 0;
	for (int32_t i = 0; i < count && n < capacity; ++i)
	{
		int32_t a = hits[i].attacker, v = hits[i].victim;
		if (a < 0 || v < 0 || a >= part->count || v >= part->count || !part->units[a].unit || !part->units[v].unit)
			continue;
		uint32_t ua = part->units[a].unit - 1, uv = part->units[v].unit - 1;
		bool seen = false;
		for (uint32_t k = 0; k < n && !seen; ++k)
			seen = attackers[k] == ua && victims[k] == uv;
		if (!seen)
		{
			attackers[n] = ua;
			victims[n] = uv;
			n++;
		}
	}
	return n;
}
