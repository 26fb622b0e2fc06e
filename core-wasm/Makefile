# Wrightwood C core. Outputs go to build/ (gitignored).
#   make wasm        build/core.wasm (+ import/export check)
#   make test        native unit tests, then the same under ASan/UBSan
#   make bench       build/bench_locate
#   make fuzz        build/fuzz_level, build/fuzz_script (libFuzzer); make fuzz-smoke runs them ~20 s + 5 s
#   make check-determinism   native vs wasm checksum on the synthetic level, and the unit world hash
#   make bench       also build/bench_units (unit movement scenarios, JSON lines)
#   make abi         the files generated from src/wasm_abi.def (build/abi.json, build/abi_replay.h,
#                    ../web/src/core/abi.generated.ts); make wasm makes them too
CLANG := clang-19
BUILD := build
SRC := src/base.c src/level.c src/grid.c src/patch.c src/locate.c src/geometry.c src/world.c src/unit_move.c src/path.c src/path_landmarks.c src/navmesh.c src/group.c src/player.c src/nodes.c src/mover.c src/light.c src/phys_world.c src/phys_joint.c src/phys_contact.c src/phys_character.c src/phys_part.c src/script_load.c src/script_vm.c src/script_state.c src/route.c src/script_debug.c src/script_fuse.c src/move.c
WASM_SRC := $(SRC) src/wasm_api.c
TEST_SRC := test/test_main.c test/test_level.c test/test_locate.c test/test_geometry.c test/test_walk.c test/test_units.c test/test_path.c test/test_navmesh.c test/test_world.c test/test_player.c test/test_preview.c test/test_group.c test/test_patch.c test/test_nodes.c test/test_mover.c test/test_script.c test/test_route.c test/scenes.c test/unit_scenes.c test/world_scenario.c test/test_physics.c test/phys_scenes.c test/test_move.c
HEADERS := $(wildcard include/ww/*.h) src/core.h src/world_core.h src/navmesh.h src/phys_core.h src/script_core.h src/wasm_abi.def src/wasm_abi.h test/scenes.h test/test_macros.h test/unit_scenes.h test/unit_fixture.h test/world_scenario.h test/phys_scenes.h
ABI_OUT := $(BUILD)/abi.json $(BUILD)/abi_replay.h ../web/src/core/abi.generated.ts
STAMP := $(shell cat $(SRC) src/wasm_api.c src/wasm_abi.def include/ww/*.h | sha256sum | cut -c1-12)

COMMON := -std=c11 -Iinclude -ffp-contract=off -DWW_BUILD_STAMP='"$(STAMP)"'
WARN := -Wall -Wextra -Werror
WASM_FLAGS := --target=wasm32-wasi --sysroot=/usr -O3 -msimd128 -mnontrapping-fptoint -mbulk-memory -flto -nostartfiles -Wl,--no-entry -Wl,-z,stack-size=1048576 \
	-Wl,--strip-debug $(COMMON) $(WARN)

.PHONY: all wasm abi test bench fuzz fuzz-smoke clean check-wasm check-determinism check-physics-determinism

all: wasm test bench

$(BUILD):
	mkdir -p $(BUILD)

wasm: $(BUILD)/core.wasm $(ABI_OUT) check-wasm

abi: $(ABI_OUT)

# The generator runs in core.wasm's target, so the struct layouts it prints are the core's.
$(BUILD)/gen_abi.wasm: scripts/gen_abi.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) --target=wasm32-wasi --sysroot=/usr -O1 $(COMMON) $(WARN) -Isrc scripts/gen_abi.c $(SRC) -o $@

# One run writes all three (a missing one, e.g. after a clean checkout, makes them again).
$(ABI_OUT) &: $(BUILD)/gen_abi.wasm scripts/gen-abi.mjs
	node --no-warnings scripts/gen-abi.mjs $(BUILD)/gen_abi.wasm $(BUILD)

$(BUILD)/core.wasm: $(WASM_SRC) $(HEADERS) | $(BUILD)
	$(CLANG) $(WASM_FLAGS) $(WASM_SRC) -o $@

# Fails unless the imports are exactly env.ww_host_log and env.ww_host_abort and the
# exports exactly the table's (build/abi.json).
check-wasm: $(BUILD)/core.wasm $(BUILD)/abi.json
	node scripts/check-wasm.mjs $(BUILD)/core.wasm $(BUILD)/abi.json
	node scripts/smoke-wasm.mjs $(BUILD)/core.wasm

$(BUILD)/test_native: $(SRC) $(TEST_SRC) $(HEADERS) | $(BUILD)
	gcc -O1 -g $(COMMON) $(WARN) -Itest $(SRC) $(TEST_SRC) -lm -o $@

$(BUILD)/test_sanitize: $(SRC) $(TEST_SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer $(COMMON) $(WARN) -Itest \
		$(SRC) $(TEST_SRC) -lm -o $@

test: $(BUILD)/test_native $(BUILD)/test_sanitize
	mkdir -p $(BUILD)/fuzz_corpus
	WW_FUZZ_SEED_DIR=$(BUILD)/fuzz_corpus ./$(BUILD)/test_native
	./$(BUILD)/test_sanitize

bench: $(BUILD)/bench_locate $(BUILD)/bench_units $(BUILD)/run_scenario $(BUILD)/run_move $(BUILD)/bench_nodes $(BUILD)/bench_physics $(BUILD)/bench_script $(BUILD)/core_bench.wasm

# The script VM without instruction budgets, natively and in wasm (tests/bench/scripts.ts).
$(BUILD)/bench_script: bench/bench_script.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O3 $(COMMON) $(WARN) -DWW_SCRIPT_BENCH bench/bench_script.c $(SRC) -lm -o $@

$(BUILD)/core_bench.wasm: $(WASM_SRC) $(HEADERS) | $(BUILD)
	$(CLANG) $(WASM_FLAGS) -DWW_SCRIPT_BENCH $(WASM_SRC) -o $@

$(BUILD)/bench_units: bench/bench_units.c test/scenes.c test/unit_scenes.c test/world_scenario.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O3 $(COMMON) $(WARN) -Itest bench/bench_units.c test/scenes.c test/unit_scenes.c test/world_scenario.c $(SRC) -lm -o $@

# Re-simulates a move natively (tests/integration/moves-cli.test.ts compares it with wasm).
$(BUILD)/run_move: bench/run_move.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O2 $(COMMON) $(WARN) bench/run_move.c $(SRC) -lm -o $@

# Replays a scenario (the core calls a Simulation made in wasm) natively through the same
# glue (src/wasm_api.c) and prints the hash.
$(BUILD)/run_scenario: bench/run_scenario.c src/wasm_api.c $(BUILD)/abi_replay.h $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O2 $(COMMON) $(WARN) -Isrc -I$(BUILD) bench/run_scenario.c src/wasm_api.c $(SRC) -lm -o $@

$(BUILD)/bench_nodes: bench/bench_nodes.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O3 $(COMMON) $(WARN) bench/bench_nodes.c $(SRC) -lm -o $@

$(BUILD)/bench_locate: bench/bench_locate.c test/scenes.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O3 $(COMMON) $(WARN) -Itest bench/bench_locate.c test/scenes.c $(SRC) -lm -o $@

fuzz: $(BUILD)/fuzz_level $(BUILD)/fuzz_script

$(BUILD)/fuzz_level: fuzz/fuzz_level.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(COMMON) $(WARN) fuzz/fuzz_level.c $(SRC) -lm -o $@

$(BUILD)/fuzz_script: fuzz/fuzz_script.c $(SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all $(COMMON) $(WARN) fuzz/fuzz_script.c $(SRC) -lm -o $@

fuzz-smoke: $(BUILD)/fuzz_level $(BUILD)/fuzz_script $(BUILD)/test_native
	mkdir -p $(BUILD)/fuzz_corpus $(BUILD)/fuzz_work $(BUILD)/fuzz_script_corpus $(BUILD)/fuzz_script_work
	WW_FUZZ_SEED_DIR=$(BUILD)/fuzz_corpus WW_FUZZ_SCRIPT_SEED_DIR=$(BUILD)/fuzz_script_corpus ./$(BUILD)/test_native > /dev/null
	./$(BUILD)/fuzz_level -max_total_time=20 -max_len=8192 -print_final_stats=1 -artifact_prefix=$(BUILD)/fuzz- $(BUILD)/fuzz_work $(BUILD)/fuzz_corpus
	./$(BUILD)/fuzz_script -max_total_time=5 -max_len=4096 -print_final_stats=1 -artifact_prefix=$(BUILD)/fuzz-script- $(BUILD)/fuzz_script_work $(BUILD)/fuzz_script_corpus

clean:
	rm -rf $(BUILD) ../web/src/core/abi.generated.ts

# Native and wasm must give the same sector for every point (checksums compared).
check-determinism: $(BUILD)/bench_locate $(BUILD)/bench_units $(BUILD)/core.wasm $(BUILD)/abi.json check-physics-determinism
	./$(BUILD)/bench_locate --synthetic 400000 1 --write $(BUILD)/synthetic.wwlv $(BUILD)/synthetic_points.f64 | head -1 > $(BUILD)/native.json
	node scripts/bench-wasm.mjs $(BUILD)/synthetic.wwlv $(BUILD)/synthetic_points.f64 1 > $(BUILD)/wasm.json
	node -e 'const f=require("fs");const a=JSON.parse(f.readFileSync("$(BUILD)/native.json"));const b=JSON.parse(f.readFileSync("$(BUILD)/wasm.json"));console.log("native", a.checksum, "wasm", b.checksum);process.exit(a.checksum===b.checksum?0:1)'
	./$(BUILD)/bench_units --determinism $(BUILD) > $(BUILD)/world_native.json
	node scripts/check-world-determinism.mjs $(BUILD)/core.wasm $(BUILD)/world_determinism.wwlv $(BUILD)/world_native.json

# The physics bench, natively and as a wasm32-wasi program of the same C (tests/bench/physics.ts
# runs both under the same clock); --hash prints the determinism scenario's hash.
PHYS_BENCH_SRC := bench/bench_physics.c test/phys_scenes.c $(SRC)

$(BUILD)/bench_physics: $(PHYS_BENCH_SRC) $(HEADERS) | $(BUILD)
	$(CLANG) -O3 -flto $(COMMON) $(WARN) -Itest $(PHYS_BENCH_SRC) -lm -o $@

$(BUILD)/bench_physics.wasm: $(PHYS_BENCH_SRC) $(HEADERS) | $(BUILD)
	$(CLANG) --target=wasm32-wasi --sysroot=/usr -O3 -flto -Wl,-z,stack-size=1048576 $(COMMON) $(WARN) -Itest $(PHYS_BENCH_SRC) -o $@

# Native and wasm must simulate the swinging crowd to the same physics hash.
check-physics-determinism: $(BUILD)/bench_physics $(BUILD)/bench_physics.wasm
	./$(BUILD)/bench_physics --hash > $(BUILD)/physics_native.txt
	node scripts/run-wasi.mjs $(BUILD)/bench_physics.wasm --hash > $(BUILD)/physics_wasm.txt
	node -e 'const f=require("fs");const a=f.readFileSync("$(BUILD)/physics_native.txt","utf8").trim(),b=f.readFileSync("$(BUILD)/physics_wasm.txt","utf8").trim();console.log("physics native",a,"wasm",b);process.exit(a===b&&a.length===16?0:1)'
