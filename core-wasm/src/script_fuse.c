// Superinstructions (script_core.h "superinstructions"): the loader's copy of the code
// with the first word of common sequences marked, so the VM dispatches once for them.
#include "script_core.h"

typedef struct wwFusion
{
	uint8_t fused, length;
	uint8_t ops[3];
} wwFusion;

// Longest first: at each instruction the first sequence that matches is taken.
static const wwFusion g_fusions[] = {
#define WW_X(name, length, first, second, third) { WW_FOP_##name, length, { WW_OP_##first, WW_OP_##second, WW_OP_##third } },
	WW_SCRIPT_FUSED_OPS(WW_X)
#undef WW_X
};

_Static_assert(WW_FOP_END <= 256, "superinstructions fit the opcode byte");

bool ww_ScriptFuse(wwContext* context, wwScriptProgram* p)
{
	p->fast = ww_Alloc(context, sizeof(uint32_t) * (p->codeCount + 1));
	if (p->fast == NULL)
		return false;
	memcpy(p->fast, p->code, sizeof(uint32_t) * p->codeCount);
	for (uint32_t f = 0; f < p->functionCount; ++f)
	{
		const wwScriptFunction* fn = p->functions + f;
		const uint32_t* code = p->code + fn->codeStart;
		for (uint32_t i = 0; i < fn->codeCount; ++i)
		{
			// Unreachable code (no stack depth) keeps its plain instructions.
			if (p->depths[fn->codeStart + i] < 0)
				continue;
			for (uint32_t k = 0; k < sizeof(g_fusions) / sizeof(g_fusions[0]); ++k)
			{
				const wwFusion* fu = g_fusions + k;
				if (i + fu->length > fn->codeCount)
					continue;
				uint32_t n = 0;
				while (n < fu->length && WW_OP(code[i + n]) == fu->ops[n])
					++n;
				if (n == fu->length)
				{
					p->fast[fn->codeStart + i] = (code[i] & 0xffffff00u) | fu->fused;
					break;
				}
			}
		}
	}
	return true;
}
