// Test runner: one suite per module; exits non-zero on the first failure.
#include "test_macros.h"

int test_level(void);
int test_locate(void);
int test_geometry(void);
int test_walk(void);
int test_units(void);
int test_path(void);
int test_navmesh(void);
int test_world(void);
int test_player(void);
int test_preview(void);
int test_group(void);
int test_route(void);
int test_move(void);
int test_patch(void);
int test_nodes(void);
int test_mover(void);
int test_physics(void);
int test_script(void);

int main(void)
{
	RUN_TEST(test_level);
	RUN_TEST(test_locate);
	RUN_TEST(test_geometry);
	RUN_TEST(test_walk);
	RUN_TEST(test_units);
	RUN_TEST(test_path);
	RUN_TEST(test_navmesh);
	RUN_TEST(test_world);
	RUN_TEST(test_player);
	RUN_TEST(test_preview);
	RUN_TEST(test_group);
	RUN_TEST(test_route);
	RUN_TEST(test_move);
	RUN_TEST(test_patch);
	RUN_TEST(test_nodes);
	RUN_TEST(test_mover);
	RUN_TEST(test_physics);
	RUN_TEST(test_script);
	printf("all tests passed\n");
	return 0;
}
