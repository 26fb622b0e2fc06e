// Re-simulates a move natively: `run_move WORDS.bin TICKS [OPPONENT_M]` reads the move's
// f64 words (little-endian, as web/src/level/packMove.ts packs them), runs
// wwMove_Simulate and prints "hash <16 hex>" — the CLI's `wrightwood move --hash` in wasm
// must print the same (tests/integration/moves-cli.test.ts).
#include "ww/move.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv)
{
	if (argc < 3)
	{
		fprintf(stderr, "usage: run_move WORDS.bin TICKS [OPPONENT_M]\n");
		return 2;
	}
	FILE* f = fopen(argv[1], "rb");
	if (f == NULL)
	{
		fprintf(stderr, "run_move: cannot open %s\n", argv[1]);
		return 1;
	}
	static double words[WW_MOVE_HEADER_WORDS + WW_MOVE_KEY_WORDS * WW_MOVE_MAX_KEYS + 1];
	size_t count = fread(words, sizeof(double), sizeof(words) / sizeof(words[0]), f);
	fclose(f);
	static wwMove move;
	size_t bad = 0;
	wwMoveError e = wwMove_Read(&move, words, count, &bad);
	if (e != WW_MOVE_OK)
	{
		fprintf(stderr, "run_move: the move is refused (error %d at word %zu)\n", (int)e, bad);
		return 1;
	}
	wwContextDef cd = wwDefaultContextDef();
	wwContext* context = wwCreateContext(&cd);
	wwMoveSimDef def = wwDefaultMoveSimDef();
	def.ticks = atoi(argv[2]);
	def.opponentDistance = argc > 3 ? atof(argv[3]) : 0.0;
	wwMoveSimResult r = wwMove_Simulate(context, &move, &def);
	printf("hash %016" PRIx64 "\n", r.hash);
	wwDestroyContext(context);
	return r.ticks == def.ticks ? 0 : 1;
}
