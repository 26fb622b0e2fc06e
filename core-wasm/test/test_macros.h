// Tiny test macros (in the spirit of Box2D's test/test_macros.h).
#pragma once

#include <math.h>
#include <stdio.h>

#define ENSURE(C)                                                                                                                \
	do                                                                                                                           \
	{                                                                                                                            \
		if (!(C))                                                                                                                \
		{                                                                                                                        \
			printf("ENSURE failed: %s (%s:%d)\n", #C, __FILE__, __LINE__);                                                       \
			return 1;                                                                                                            \
		}                                                                                                                        \
	} while (0)

#define ENSURE_NEAR(A, B, TOL)                                                                                                   \
	do                                                                                                                           \
	{                                                                                                                            \
		double ensureA_ = (A), ensureB_ = (B);                                                                                   \
		if (!(fabs(ensureA_ - ensureB_) <= (TOL)))                                                                               \
		{                                                                                                                        \
			printf("ENSURE_NEAR failed: %s = %.17g, %s = %.17g (%s:%d)\n", #A, ensureA_, #B, ensureB_, __FILE__, __LINE__);      \
			return 1;                                                                                                            \
		}                                                                                                                        \
	} while (0)

#define ENSURE_EQ_INT(A, B)                                                                                                      \
	do                                                                                                                           \
	{                                                                                                                            \
		long long ensureA_ = (long long)(A), ensureB_ = (long long)(B);                                                          \
		if (ensureA_ != ensureB_)                                                                                                \
		{                                                                                                                        \
			printf("ENSURE_EQ failed: %s = %lld, %s = %lld (%s:%d)\n", #A, ensureA_, #B, ensureB_, __FILE__, __LINE__);          \
			return 1;                                                                                                            \
		}                                                                                                                        \
	} while (0)

#define RUN_TEST(T)                                                                                                              \
	do                                                                                                                           \
	{                                                                                                                            \
		int result_ = T();                                                                                                       \
		if (result_ != 0)                                                                                                        \
		{                                                                                                                        \
			printf("test failed: " #T "\n");                                                                                     \
			return 1;                                                                                                            \
		}                                                                                                                        \
		printf("test passed: " #T "\n");                                                                                         \
	} while (0)
