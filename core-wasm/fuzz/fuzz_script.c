// libFuzzer target: the script section of a level blob (src/script_load.c) and the VM
// on whatever the loader accepts. The input is a script section, placed after a
// one-sector level; a section that loads is run for a few ticks, snapshotted and
// restored into a second world (same hash), with a player walking and pressing use
// (edge handlers run), then edited while it plays (a hot swap, restored again), so a
// validated program that could make the VM read out of bounds or hang shows up here. Seeds: test/test_script.c's
// programs (WW_FUZZ_SCRIPT_SEED_DIR).
#include "ww/level.h"
#include "ww/script.h"
#include "ww/world.h"

#include <stdlib.h>
#include <string.h>

static void put32(uint8_t* p, uint32_t v)
{
	memcpy(p, &v, 4);
}

// A 100 x 100 square sector, then the section: a version 2 blob.
static uint8_t* levelWith(const uint8_t* section, size_t size, size_t* total)
{
	size_t base = 32 + 4 * 8 + 24 + 8 + 4 * 12;
	*total = base + size;
	uint8_t* b = calloc(1, *total + 1);
	memcpy(b, "WWLV", 4);
	b[4] = 2;
	b[6] = 32;
	put32(b + 8, (uint32_t)*total);
	put32(b + 12, 4);
	put32(b + 16, 1);
	put32(b + 20, 1);
	put32(b + 24, 4);
	put32(b + 28, (uint32_t)size);
	const int32_t xy[8] = { 0, 0, 100, 0, 100, 100, 0, 100 };
	memcpy(b + 32, xy, sizeof(xy));
	uint8_t* sector = b + 64;
	put32(sector + 4, 128);
	put32(sector + 8, 160);
	put32(sector + 16, 1);
	uint8_t* loop = sector + 24;
	put32(loop + 4, 4);
	uint8_t* edges = loop + 8;
	for (uint32_t k = 0; k < 4; ++k)
	{
		put32(edges + 12 * k, k);
		put32(edges + 12 * k + 4, 0xffffffffu);
	}
	memcpy(b + base, section, size);
	return b;
}

int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
	if (size % 4 != 0)
		size -= size % 4;
	wwContextDef cdef = wwDefaultContextDef();
	cdef.memoryLimit = 96u << 20;
	wwContext* context = wwCreateContext(&cdef);
	size_t total;
	uint8_t* blob = levelWith(data, size, &total);
	wwLevelDef def = wwDefaultLevelDef();
	def.blob = blob;
	def.size = total;
	wwLoadResult r;
	wwLevelId level = wwCreateLevel(context, &def, &r);
	if ((level.index1 != 0) != (r.code == WW_LOAD_OK) || strlen(r.message) >= WW_MAX_ERROR_MESSAGE)
		abort();
	if (level.index1 != 0)
	{
		wwWorldDef wd = wwDefaultWorldDef();
		wd.level = level;
		wwWorldId a = wwCreateWorld(context, &wd);
		wwWorldId b = wwCreateWorld(context, &wd);
		// A walking player that presses use every tick: use and cross handlers run too.
		wwPlayerDef pd = wwDefaultPlayerDef();
		pd.position = wwMakeVec2(30, 40);
		pd.yaw = 0.5;
		wwPlayerId pa = wwWorld_CreatePlayer(context, a, &pd);
		wwPlayer_SetInput(context, pa, (wwPlayerInput){ { 240, 120 }, 0.5 });
		for (int t = 0; t < 4; ++t)
		{
			wwPlayer_Use(context, pa);
			wwWorld_Step(context, a);
		}
		size_t n = wwWorld_GetSnapshotSize(context, a);
		uint8_t* snap = malloc(n ? n : 1);
		if (wwWorld_Snapshot(context, a, snap, n) != n || wwWorld_Restore(context, b, snap, n) != WW_RESTORE_OK)
			abort();
		wwPlayerId pb = { pa.index1, b.index1, pa.generation };
		// World b runs under the debugger: breakpoints spread over the code, every pause
		// inspected and resumed by each kind of step in turn. It must end as a does.
		uint32_t codeCount = 0, marks[64], markCount = 0;
		if (size >= 32) // an empty input is a level without a script section
			memcpy(&codeCount, data + 28, 4);
		for (uint32_t i = 0; i < codeCount && markCount < 64; i += 1 + codeCount / 64)
			marks[markCount++] = i;
		for (int t = 0; t < 4; ++t)
		{
			wwPlayer_Use(context, pa);
			wwPlayer_Use(context, pb);
			wwWorld_Step(context, a);
			wwWorld_SetScriptBreakpoints(context, b, marks, markCount);
			if (t == 1)
				wwWorld_PauseScripts(context, b); // Pause: the next line any thread starts
			wwWorld_Step(context, b);
			for (int k = 0; k < 256 && wwWorld_GetScriptPause(context, b).reason != WW_PAUSE_NONE; ++k)
			{
				wwScriptPause pause = wwWorld_GetScriptPause(context, b);
				wwScriptThreadInfo threads[8];
				wwScriptFrameInfo frames[8];
				uint8_t values[1024];
				wwWorld_GetScriptThreads(context, b, threads, 8);
				uint32_t frameCount = wwWorld_GetScriptFrames(context, b, pause.thread, frames, 8);
				for (uint32_t f = 0; f < frameCount && f < 8; ++f)
					wwWorld_GetScriptValues(context, b, pause.thread, f, values, sizeof(values));
				// The globals (up to 65536 of them) at the first pauses only: they cost the same
				// every time, and 256 times a tick made one input take 40 s.
				if (k < 4)
					wwWorld_GetScriptValues(context, b, 0, UINT32_MAX, values, sizeof(values));
				wwWorld_ResumeScripts(context, b, (wwScriptResume)(k % 4));
			}
			// Still paused after that many: the rest of the tick without breakpoints.
			wwWorld_SetScriptBreakpoints(context, b, NULL, 0);
			wwWorld_ResumeScripts(context, b, WW_RESUME_CONTINUE);
		}
		if (wwWorld_Hash(context, a) != wwWorld_Hash(context, b))
			abort();
		free(snap);
		// A script edit while it plays: the same program with another source line for its
		// first instruction (other bytes, so the VM swaps; every function keeps its waits,
		// so every waiting thread moves). The swapped world runs on, and a snapshot of it
		// restores into a fresh world that runs alike.
		uint32_t version = 0, globalCount = 0;
		if (size >= 40)
		{
			memcpy(&version, data + 4, 4);
			memcpy(&globalCount, data + 24, 4);
		}
		uint64_t tail = 4ull * codeCount + (version == WW_SCRIPT_VERSION_GLOBALS ? 4ull * globalCount : 0);
		if (codeCount > 0 && tail <= size)
		{
			uint8_t* edited = malloc(size);
			memcpy(edited, data, size);
			edited[size - tail] ^= 1;
			size_t editedTotal;
			uint8_t* editedBlob = levelWith(edited, size, &editedTotal);
			wwLevelDef editedDef = wwDefaultLevelDef();
			editedDef.blob = editedBlob;
			editedDef.size = editedTotal;
			wwLevelId level2 = wwCreateLevel(context, &editedDef, &r);
			if (level2.index1 == 0)
				abort(); // a source line is any number: the edit loads as the original did
			if (!wwWorld_SetLevel(context, a, level2))
				abort();
			for (int t = 0; t < 3; ++t)
			{
				wwPlayer_Use(context, pa);
				wwWorld_Step(context, a);
			}
			wwWorldDef wd2 = wwDefaultWorldDef();
			wd2.level = level2;
			wwWorldId c = wwCreateWorld(context, &wd2);
			size_t m = wwWorld_GetSnapshotSize(context, a);
			uint8_t* snap2 = malloc(m ? m : 1);
			if (wwWorld_Snapshot(context, a, snap2, m) != m || wwWorld_Restore(context, c, snap2, m) != WW_RESTORE_OK)
				abort();
			for (int t = 0; t < 2; ++t)
			{
				wwWorld_Step(context, a);
				wwWorld_Step(context, c);
			}
			if (wwWorld_Hash(context, a) != wwWorld_Hash(context, c))
				abort();
			free(snap2);
			free(editedBlob);
			free(edited);
		}
	}
	free(blob);
	wwDestroyContext(context);
	return 0;
}
