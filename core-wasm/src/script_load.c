// The script section of a compiled level: validation of every byte
// (docs/compiled-level.md "Scripts") and the program built from it. After
// validation the VM trusts the bytecode: every operand is in range and the stack
// depth at every instruction is known, so the VM checks only values' types.
#include "script_core.h"

#define WW_SCRIPT_HEADER 40u
#define WW_SCRIPT_FUNCTION 24u
#define WW_SCRIPT_HANDLER 20u
#define WW_SCRIPT_EDGE 24u
#define WW_SCRIPT_MAX_COORD (1 << 20)

typedef enum wwOperand
{
	WW_OPERAND_NONE,
	WW_OPERAND_CONST,
	WW_OPERAND_CSTR,
	WW_OPERAND_INT,
	WW_OPERAND_COUNT24,
	WW_OPERAND_LOCAL,
	WW_OPERAND_GLOBAL,
	WW_OPERAND_JUMP,
	WW_OPERAND_FUNC,
	WW_OPERAND_COUNT,
	WW_OPERAND_EVENT,
	WW_OPERAND_SURF,
	WW_OPERAND_BUILTIN,
	WW_OPERAND_FORLOOP,
	WW_OPERAND_CALLV,
	WW_OPERAND_RAISE,
} wwOperand;

typedef struct wwOpInfo
{
	const char* name;
	uint8_t operand;
	int8_t pops, pushes;
} wwOpInfo;

static const wwOpInfo g_ops[WW_OP_COUNT] = {
#define WW_X(name, operand, pops, pushes, doc) { #name, WW_OPERAND_##operand, pops, pushes },
	WW_SCRIPT_OPS(WW_X)
#undef WW_X
};

static const uint8_t g_builtinArgs[WW_BUILTIN_COUNT][2] = {
#define WW_X(name, id, minArgs, maxArgs, doc) [id] = { minArgs, maxArgs },
	WW_SCRIPT_BUILTINS(WW_X)
#undef WW_X
};

// "script: <text>[ <n>] at byte <offset>", code WW_LOAD_BAD_SCRIPT.
static wwLoadError ww_ScriptFail(wwLoadResult* r, uint32_t offset, const char* text, const char* label, int64_t n)
{
	if (r != NULL)
	{
		r->code = WW_LOAD_BAD_SCRIPT;
		r->byteOffset = offset;
		wwStr s = { r->message, WW_MAX_ERROR_MESSAGE, 0 };
		r->message[0] = 0;
		ww_StrAppend(&s, "script: ");
		ww_StrAppend(&s, text);
		if (label != NULL)
		{
			ww_StrAppend(&s, label);
			ww_StrAppendInt(&s, n);
		}
		ww_StrAppend(&s, " at byte ");
		ww_StrAppendInt(&s, offset);
	}
	return WW_LOAD_BAD_SCRIPT;
}

typedef struct wwLayout
{
	uint32_t constantCount, eventCount, functionCount, handlerCount, globalCount, codeCount, edgeCount;
	int32_t init;
	uint32_t eventOffset, functionOffset, handlerOffset, edgeOffset, codeOffset, lineOffset;
	uint32_t globalNameOffset; // version 3: the globals' names after the lines; 0 before it
} wwLayout;

static wwLoadError ww_ReadLayout(const uint8_t* b, uint32_t size, uint32_t base, wwLayout* l, wwLoadResult* r)
{
	if (size < WW_SCRIPT_HEADER)
		return ww_ScriptFail(r, base, "section shorter than its header: ", "", size);
	if (b[0] != 'W' || b[1] != 'W' || b[2] != 'S' || b[3] != 'C')
		return ww_ScriptFail(r, base, "bad magic (expected WWSC)", NULL, 0);
	uint32_t version = ww_ReadU32(b + 4);
	if (version != WW_SCRIPT_VERSION && version != WW_SCRIPT_VERSION_EDGES && version != WW_SCRIPT_VERSION_GLOBALS)
		return ww_ScriptFail(r, base + 4, "unsupported version ", "", version);
	static const uint32_t limits[6] = { WW_SCRIPT_MAX_CONSTANTS, WW_SCRIPT_MAX_EVENTS, WW_SCRIPT_MAX_FUNCTIONS,
		WW_SCRIPT_MAX_HANDLERS, WW_SCRIPT_MAX_GLOBALS, WW_SCRIPT_MAX_CODE };
	static const char* names[6] = { "constantCount ", "eventCount ", "functionCount ", "handlerCount ", "globalCount ",
		"codeCount " };
	uint32_t counts[6];
	for (int i = 0; i < 6; ++i)
	{
		counts[i] = ww_ReadU32(b + 8 + 4 * i);
		if (counts[i] > limits[i])
			return ww_ScriptFail(r, base + 8 + 4 * (uint32_t)i, names[i], "over its limit: ", counts[i]);
	}
	l->constantCount = counts[0];
	l->eventCount = counts[1];
	l->functionCount = counts[2];
	l->handlerCount = counts[3];
	l->globalCount = counts[4];
	l->codeCount = counts[5];
	l->init = ww_ReadI32(b + 32);
	// Version 1: a reserved 0; version 2: the edge table's length.
	l->edgeCount = ww_ReadU32(b + 36);
	if (version == WW_SCRIPT_VERSION && l->edgeCount != 0)
		return ww_ScriptFail(r, base + 36, "reserved header field not 0: ", "", l->edgeCount);
	if (l->edgeCount > WW_SCRIPT_MAX_EDGES)
		return ww_ScriptFail(r, base + 36, "edgeCount ", "over its limit: ", l->edgeCount);
	// Constants are variable-sized: walk them.
	uint32_t at = WW_SCRIPT_HEADER;
	for (uint32_t i = 0; i < l->constantCount; ++i)
	{
		if (size - at < 8)
			return ww_ScriptFail(r, base + at, "constant table truncated at constant ", "", i);
		uint32_t kind = ww_ReadU32(b + at);
		if (kind == 0)
		{
			if (size - at < 12)
				return ww_ScriptFail(r, base + at, "number constant truncated: constant ", "", i);
			at += 12;
		}
		else if (kind == 1)
		{
			uint32_t length = ww_ReadU32(b + at + 4);
			uint64_t padded = ((uint64_t)length + 3) & ~(uint64_t)3;
			if (padded > size - at - 8)
				return ww_ScriptFail(r, base + at + 4, "string constant runs past the section: length ", "", length);
			at += 8 + (uint32_t)padded;
		}
		else
			return ww_ScriptFail(r, base + at, "bad constant kind ", "", kind);
	}
	uint64_t rest = (uint64_t)4 * l->eventCount + (uint64_t)WW_SCRIPT_FUNCTION * l->functionCount +
		(uint64_t)WW_SCRIPT_HANDLER * l->handlerCount + (uint64_t)WW_SCRIPT_EDGE * l->edgeCount + (uint64_t)8 * l->codeCount +
		(version == WW_SCRIPT_VERSION_GLOBALS ? (uint64_t)4 * l->globalCount : 0);
	if (rest != (uint64_t)(size - at))
		return ww_ScriptFail(r, base + 8, "section size does not match its counts: bytes after the constants ", "", size - at);
	l->eventOffset = at;
	l->functionOffset = l->eventOffset + 4 * l->eventCount;
	l->handlerOffset = l->functionOffset + WW_SCRIPT_FUNCTION * l->functionCount;
	l->edgeOffset = l->handlerOffset + WW_SCRIPT_HANDLER * l->handlerCount;
	l->codeOffset = l->edgeOffset + WW_SCRIPT_EDGE * l->edgeCount;
	l->lineOffset = l->codeOffset + 4 * l->codeCount;
	l->globalNameOffset = version == WW_SCRIPT_VERSION_GLOBALS ? l->lineOffset + 4 * l->codeCount : 0;
	return WW_LOAD_OK;
}

// Offsets of the constants (the walk again, now known to be in bounds).
static void ww_ConstantOffsets(const uint8_t* b, const wwLayout* l, uint32_t* offsets)
{
	uint32_t at = WW_SCRIPT_HEADER;
	for (uint32_t i = 0; i < l->constantCount; ++i)
	{
		offsets[i] = at;
		at += ww_ReadU32(b + at) == 0 ? 12 : 8 + ((ww_ReadU32(b + at + 4) + 3) & ~3u);
	}
}

static bool ww_IsString(const uint8_t* b, const uint32_t* offsets, uint32_t count, uint32_t k)
{
	return k < count && ww_ReadU32(b + offsets[k]) == 1;
}

// Stack effect of one instruction (the operand already checked).
static void ww_Effect(const uint8_t* b, const wwLayout* l, uint32_t word, int* pops, int* pushes)
{
	uint32_t op = WW_OP(word);
	*pops = g_ops[op].pops;
	*pushes = g_ops[op].pushes;
	if (*pops >= 0)
		return;
	switch (op)
	{
		case WW_OP_MAKE_LIST:
		case WW_OP_CALL_VALUE:
			*pops = (int)WW_OP_A(word) + (op == WW_OP_CALL_VALUE ? 1 : 0);
			break;
		case WW_OP_CALL_BUILTIN:
		case WW_OP_RAISE:
			*pops = (int)WW_OP_A8(word);
			break;
		default: // CALL, SPAWN: the callee's parameters
			*pops = (int)ww_ReadU16(b + l->functionOffset + WW_SCRIPT_FUNCTION * WW_OP_A(word) + 8);
			break;
	}
}

static wwLoadError ww_CheckOperand(const uint8_t* b, const wwLayout* l, const uint32_t* offsets, uint32_t sectorCount,
	uint32_t word, uint32_t codeCount, uint32_t localCount, uint32_t at, wwLoadResult* r)
{
	uint32_t op = WW_OP(word), a = WW_OP_A(word), a8 = WW_OP_A8(word), b16 = WW_OP_B16(word);
	switch (g_ops[op].operand)
	{
		case WW_OPERAND_NONE:
			return a == 0 ? WW_LOAD_OK : ww_ScriptFail(r, at, "operand of an operand-less instruction: ", "", a);
		case WW_OPERAND_CONST:
			if (a >= l->constantCount || ww_IsString(b, offsets, l->constantCount, a))
				return ww_ScriptFail(r, at, "not a number constant: ", "", a);
			return WW_LOAD_OK;
		case WW_OPERAND_CSTR:
			return ww_IsString(b, offsets, l->constantCount, a) ? WW_LOAD_OK
																: ww_ScriptFail(r, at, "not a string constant: ", "", a);
		case WW_OPERAND_INT:
			return WW_LOAD_OK;
		case WW_OPERAND_COUNT24:
			if (op == WW_OP_PUSH_SECTOR && a >= sectorCount)
				return ww_ScriptFail(r, at, "sector out of range: ", "", a);
			return WW_LOAD_OK;
		case WW_OPERAND_LOCAL:
			return a < localCount ? WW_LOAD_OK : ww_ScriptFail(r, at, "local slot out of range: ", "", a);
		case WW_OPERAND_GLOBAL:
			return a < l->globalCount ? WW_LOAD_OK : ww_ScriptFail(r, at, "global out of range: ", "", a);
		case WW_OPERAND_JUMP:
			return a < codeCount ? WW_LOAD_OK : ww_ScriptFail(r, at, "jump target out of the function: ", "", a);
		case WW_OPERAND_FUNC:
			return a < l->functionCount ? WW_LOAD_OK : ww_ScriptFail(r, at, "function out of range: ", "", a);
		case WW_OPERAND_COUNT:
			return a <= WW_SCRIPT_MAX_STACK ? WW_LOAD_OK : ww_ScriptFail(r, at, "list size over the stack limit: ", "", a);
		case WW_OPERAND_EVENT:
			return a < l->eventCount ? WW_LOAD_OK : ww_ScriptFail(r, at, "event out of range: ", "", a);
		case WW_OPERAND_SURF:
			return a <= 1 ? WW_LOAD_OK : ww_ScriptFail(r, at, "surface not 0 or 1: ", "", a);
		case WW_OPERAND_BUILTIN:
			if (b16 >= WW_BUILTIN_COUNT)
				return ww_ScriptFail(r, at, "unknown built-in ", "", b16);
			if (a8 < g_builtinArgs[b16][0] || a8 > g_builtinArgs[b16][1])
				return ww_ScriptFail(r, at, "bad argument count for a built-in: ", "", a8);
			return WW_LOAD_OK;
		case WW_OPERAND_FORLOOP:
			if ((uint64_t)a8 + 1 >= localCount)
				return ww_ScriptFail(r, at, "loop slots out of range: ", "", a8);
			return b16 < codeCount ? WW_LOAD_OK : ww_ScriptFail(r, at, "jump target out of the function: ", "", b16);
		case WW_OPERAND_CALLV:
			return a <= WW_SCRIPT_MAX_ARGS ? WW_LOAD_OK : ww_ScriptFail(r, at, "too many arguments: ", "", a);
		case WW_OPERAND_RAISE:
			if (a8 > WW_SCRIPT_MAX_ARGS)
				return ww_ScriptFail(r, at, "too many event arguments: ", "", a8);
			return b16 < l->eventCount ? WW_LOAD_OK : ww_ScriptFail(r, at, "event out of range: ", "", b16);
	}
	return ww_ScriptFail(r, at, "bad operand kind", NULL, 0);
}

// Operands, then the stack depth at every instruction by a worklist over the
// control flow: every path must reach each instruction with the same depth, never
// pop below zero, never exceed WW_SCRIPT_MAX_STACK, and never run past the end.
static wwLoadError ww_CheckFunction(wwContext* context, const uint8_t* b, const wwLayout* l, const uint32_t* offsets,
	uint32_t sectorCount, uint32_t index, uint32_t base, uint32_t* maxStackOut, int32_t* depthOut, wwLoadResult* r)
{
	const uint8_t* f = b + l->functionOffset + WW_SCRIPT_FUNCTION * index;
	uint32_t start = ww_ReadU32(f), count = ww_ReadU32(f + 4), locals = ww_ReadU16(f + 10);
	const uint8_t* code = b + l->codeOffset + 4 * start;
	for (uint32_t pc = 0; pc < count; ++pc)
	{
		uint32_t word = ww_ReadU32(code + 4 * pc);
		uint32_t at = base + l->codeOffset + 4 * (start + pc);
		if (WW_OP(word) >= WW_OP_COUNT)
			return ww_ScriptFail(r, at, "unknown opcode ", "", WW_OP(word));
		wwLoadError e = ww_CheckOperand(b, l, offsets, sectorCount, word, count, locals, at, r);
		if (e != WW_LOAD_OK)
			return e;
	}
	int32_t* depth = ww_Alloc(context, sizeof(int32_t) * count);
	uint32_t* work = ww_Alloc(context, sizeof(uint32_t) * count);
	if (depth == NULL || work == NULL)
	{
		ww_Free(context, depth);
		ww_Free(context, work);
		r->code = WW_LOAD_OUT_OF_MEMORY;
		return WW_LOAD_OUT_OF_MEMORY;
	}
	for (uint32_t i = 0; i < count; ++i)
		depth[i] = -1;
	uint32_t top = 0, maxStack = 0;
	depth[0] = 0;
	work[top++] = 0;
	wwLoadError result = WW_LOAD_OK;
	while (top > 0 && result == WW_LOAD_OK)
	{
		uint32_t pc = work[--top];
		uint32_t word = ww_ReadU32(code + 4 * pc), op = WW_OP(word);
		uint32_t at = base + l->codeOffset + 4 * (start + pc);
		int pops, pushes;
		ww_Effect(b, l, word, &pops, &pushes);
		int d = depth[pc];
		if (d < pops)
		{
			result = ww_ScriptFail(r, at, "stack underflow: depth ", "", d);
			break;
		}
		d = d - pops + pushes;
		if (d > WW_SCRIPT_MAX_STACK)
		{
			result = ww_ScriptFail(r, at, "stack deeper than the limit: ", "", d);
			break;
		}
		if ((uint32_t)d > maxStack)
			maxStack = (uint32_t)d;
		uint32_t next[2];
		uint32_t n = 0;
		if (op == WW_OP_JUMP)
			next[n++] = WW_OP_A(word);
		else if (op == WW_OP_JUMP_IF_FALSE || op == WW_OP_JUMP_IF_TRUE)
		{
			next[n++] = pc + 1;
			next[n++] = WW_OP_A(word);
		}
		else if (op == WW_OP_FOR_LOOP || op == WW_OP_FOR_PREP)
		{
			next[n++] = pc + 1;
			next[n++] = WW_OP_B16(word);
		}
		else if (op != WW_OP_RETURN)
			next[n++] = pc + 1;
		for (uint32_t k = 0; k < n; ++k)
		{
			if (next[k] >= count)
			{
				result = ww_ScriptFail(r, at, "control runs past the end of function ", "", index);
				break;
			}
			if (depth[next[k]] < 0)
			{
				depth[next[k]] = d;
				work[top++] = next[k];
			}
			else if (depth[next[k]] != d)
			{
				result = ww_ScriptFail(r, at, "stack depth differs where paths join: ", "", d);
				break;
			}
		}
	}
	if (depthOut != NULL && result == WW_LOAD_OK)
		memcpy(depthOut, depth, sizeof(int32_t) * count);
	ww_Free(context, depth);
	ww_Free(context, work);
	*maxStackOut = maxStack;
	return result;
}

static wwLoadError ww_CheckTables(const uint8_t* b, const wwLayout* l, const uint32_t* offsets, uint32_t sectorCount,
	uint32_t vertexCount, uint32_t base, wwLoadResult* r)
{
	for (uint32_t i = 0; i < l->eventCount; ++i)
	{
		if (!ww_IsString(b, offsets, l->constantCount, ww_ReadU32(b + l->eventOffset + 4 * i)))
			return ww_ScriptFail(r, base + l->eventOffset + 4 * i, "event name is not a string constant: event ", "", i);
	}
	for (uint32_t i = 0; l->globalNameOffset != 0 && i < l->globalCount; ++i)
	{
		if (!ww_IsString(b, offsets, l->constantCount, ww_ReadU32(b + l->globalNameOffset + 4 * i)))
			return ww_ScriptFail(r, base + l->globalNameOffset + 4 * i, "global name is not a string constant: global ", "", i);
	}
	// Functions tile the code in order: the loader keeps one stack depth per
	// instruction, so two functions sharing an instruction would disagree about it.
	uint32_t nextStart = 0;
	for (uint32_t i = 0; i < l->functionCount; ++i)
	{
		uint32_t at = l->functionOffset + WW_SCRIPT_FUNCTION * i;
		const uint8_t* f = b + at;
		uint32_t start = ww_ReadU32(f), count = ww_ReadU32(f + 4), params = ww_ReadU16(f + 8), locals = ww_ReadU16(f + 10);
		if (count == 0 || count > WW_SCRIPT_MAX_FUNCTION_CODE || (uint64_t)start + count > l->codeCount)
			return ww_ScriptFail(r, base + at, "function code range out of the code: function ", "", i);
		if (start != nextStart)
			return ww_ScriptFail(r, base + at, "function code does not start where the previous one ends: function ", "", i);
		nextStart = start + count;
		if (params > locals || locals > WW_SCRIPT_MAX_LOCALS)
			return ww_ScriptFail(r, base + at + 8, "bad parameter or local count: function ", "", i);
		if (!ww_IsString(b, offsets, l->constantCount, ww_ReadU32(f + 12)) ||
			!ww_IsString(b, offsets, l->constantCount, ww_ReadU32(f + 16)))
			return ww_ScriptFail(r, base + at + 12, "function name or file not a string constant: function ", "", i);
		if (ww_ReadU32(f + 20) != 0)
			return ww_ScriptFail(r, base + at + 20, "reserved function field not 0: function ", "", i);
	}
	if (nextStart != l->codeCount)
		return ww_ScriptFail(r, base + l->codeOffset + 4 * nextStart, "code belongs to no function: instruction ", "", nextStart);
	for (uint32_t i = 0; i < l->handlerCount; ++i)
	{
		uint32_t at = l->handlerOffset + WW_SCRIPT_HANDLER * i;
		const uint8_t* h = b + at;
		uint32_t kind = ww_ReadU32(h), function = ww_ReadU32(h + 8), flags = ww_ReadU32(h + 12);
		int32_t arg = ww_ReadI32(h + 4);
		if (kind >= WW_HANDLER_KIND_COUNT)
			return ww_ScriptFail(r, base + at, "bad handler kind ", "", kind);
		if (function >= l->functionCount)
			return ww_ScriptFail(r, base + at + 8, "handler function out of range: ", "", function);
		uint32_t params = ww_ReadU16(b + l->functionOffset + WW_SCRIPT_FUNCTION * function + 8);
		bool place = kind == WW_HANDLER_ENTER || kind == WW_HANDLER_LEAVE;
		bool edge = kind == WW_HANDLER_USE || kind == WW_HANDLER_CROSS;
		bool goal = kind == WW_HANDLER_ARRIVE || kind == WW_HANDLER_FAIL;
		uint32_t maxParams = kind == WW_HANDLER_EVENT ? WW_SCRIPT_MAX_ARGS
			: kind == WW_HANDLER_HIT                  ? 2
			: place || edge || goal                   ? 1
													  : 0;
		if (params > maxParams)
			return ww_ScriptFail(r, base + at + 8, "handler function takes too many parameters: ", "", params);
		bool argOk = kind == WW_HANDLER_START || kind == WW_HANDLER_HIT ? arg == 0
			: goal                                                      ? arg >= 0 && arg <= WW_MAX_UNITS
			: place                                                     ? arg >= 0 && (uint32_t)arg < sectorCount
			: edge                                                      ? arg >= 0 && (uint32_t)arg < l->edgeCount
			: kind == WW_HANDLER_TIMER                                  ? arg >= 1
																		: arg >= 0 && (uint32_t)arg < l->eventCount;
		if (!argOk)
			return ww_ScriptFail(r, base + at + 4, "bad handler argument ", "", arg);
		// Who may trigger it: enter, leave and cross 1 player, 2 units, 3 both; use only the player.
		bool flagsOk = place || kind == WW_HANDLER_CROSS ? flags >= 1 && flags <= 3
			: kind == WW_HANDLER_USE                     ? flags == WW_HANDLER_WHO_PLAYER
														 : flags == 0;
		if (!flagsOk)
			return ww_ScriptFail(r, base + at + 12, "bad handler flags ", "", flags);
		if (!ww_IsString(b, offsets, l->constantCount, ww_ReadU32(h + 16)))
			return ww_ScriptFail(r, base + at + 16, "handler description not a string constant: handler ", "", i);
	}
	// Edges: two vertices of the level, and the compiled coordinates of the ends no loop
	// uses (map units, the level's range).
	for (uint32_t i = 0; i < l->edgeCount; ++i)
	{
		uint32_t at = l->edgeOffset + WW_SCRIPT_EDGE * i;
		for (uint32_t k = 0; k < 2; ++k)
			if (ww_ReadU32(b + at + 4 * k) >= vertexCount)
				return ww_ScriptFail(r, base + at + 4 * k, "edge vertex out of range: ", "", ww_ReadU32(b + at + 4 * k));
		int32_t c[4];
		for (int k = 0; k < 4; ++k)
		{
			c[k] = ww_ReadI32(b + at + 8 + 4 * (uint32_t)k);
			if (c[k] < -WW_SCRIPT_MAX_COORD || c[k] > WW_SCRIPT_MAX_COORD)
				return ww_ScriptFail(r, base + at + 8 + 4 * (uint32_t)k, "edge coordinate out of range: ", "", c[k]);
		}
	}
	if (l->init < -1 || l->init >= (int32_t)l->functionCount ||
		(l->init >= 0 && ww_ReadU16(b + l->functionOffset + WW_SCRIPT_FUNCTION * (uint32_t)l->init + 8) != 0))
		return ww_ScriptFail(r, base + 32, "bad init function ", "", l->init);
	return WW_LOAD_OK;
}

static wwLoadError ww_ValidateWith(wwContext* context, const uint8_t* b, uint32_t sectorCount, uint32_t vertexCount,
	uint32_t base, wwLoadResult* r, wwLayout* l, uint32_t* offsets, uint32_t* maxStacks, int32_t* depths)
{
	wwLoadError e = ww_CheckTables(b, l, offsets, sectorCount, vertexCount, base, r);
	for (uint32_t i = 0; e == WW_LOAD_OK && i < l->functionCount; ++i)
	{
		const uint8_t* f = b + l->functionOffset + WW_SCRIPT_FUNCTION * i;
		e = ww_CheckFunction(
			context, b, l, offsets, sectorCount, i, base, &maxStacks[i], depths ? depths + ww_ReadU32(f) : NULL, r);
	}
	return e;
}

// Layout, tables, then every function; offsets and max stacks are returned when asked for.
static wwLoadError ww_ScriptCheck(wwContext* context, const uint8_t* b, uint32_t size, uint32_t sectorCount, uint32_t vertexCount,
	uint32_t base, wwLoadResult* r, uint32_t** offsetsOut, uint32_t** maxStacksOut, int32_t* depths, wwLayout* l)
{
	wwLoadResult local;
	if (r == NULL)
		r = &local;
	wwLoadError e = ww_ReadLayout(b, size, base, l, r);
	if (e != WW_LOAD_OK)
		return e;
	uint32_t* offsets = ww_Alloc(context, sizeof(uint32_t) * (l->constantCount + 1));
	uint32_t* maxStacks = ww_Alloc(context, sizeof(uint32_t) * (l->functionCount + 1));
	if (offsets == NULL || maxStacks == NULL)
	{
		ww_Free(context, offsets);
		ww_Free(context, maxStacks);
		r->code = WW_LOAD_OUT_OF_MEMORY;
		return WW_LOAD_OUT_OF_MEMORY;
	}
	ww_ConstantOffsets(b, l, offsets);
	e = ww_ValidateWith(context, b, sectorCount, vertexCount, base, r, l, offsets, maxStacks, depths);
	if (e != WW_LOAD_OK || offsetsOut == NULL)
	{
		ww_Free(context, offsets);
		ww_Free(context, maxStacks);
		return e;
	}
	*offsetsOut = offsets;
	*maxStacksOut = maxStacks;
	return WW_LOAD_OK;
}

wwLoadError ww_ScriptValidate(wwContext* context, const uint8_t* bytes, uint32_t size, uint32_t sectorCount, uint32_t vertexCount,
	uint32_t base, wwLoadResult* result)
{
	wwLayout l;
	return ww_ScriptCheck(context, bytes, size, sectorCount, vertexCount, base, result, NULL, NULL, NULL, &l);
}

void ww_ScriptFree(wwContext* context, wwScriptProgram* p)
{
	if (p == NULL)
		return;
	ww_Free(context, p->bytes);
	ww_Free(context, p->constants);
	ww_Free(context, p->events);
	ww_Free(context, p->functions);
	ww_Free(context, p->handlers);
	ww_Free(context, p->edges);
	ww_Free(context, p->code);
	ww_Free(context, p->fast);
	ww_Free(context, p->lines);
	ww_Free(context, p->globalNames);
	ww_Free(context, p->depths);
	ww_Free(context, p);
}

wwScriptProgram* ww_ScriptLoad(wwContext* context, const uint8_t* b, uint32_t size, uint32_t sectorCount, uint32_t vertexCount)
{
	wwLayout l;
	uint32_t *offsets = NULL, *maxStacks = NULL;
	if (size < WW_SCRIPT_HEADER)
		return NULL;
	uint32_t codeCount = ww_ReadU32(b + 28);
	if (codeCount > WW_SCRIPT_MAX_CODE)
		return NULL;
	int32_t* depths = ww_Alloc(context, sizeof(int32_t) * (codeCount + 1));
	if (depths == NULL)
		return NULL;
	if (ww_ScriptCheck(context, b, size, sectorCount, vertexCount, 0, NULL, &offsets, &maxStacks, depths, &l) != WW_LOAD_OK)
	{
		ww_Free(context, depths);
		return NULL;
	}
	wwScriptProgram* p = ww_Alloc(context, sizeof(wwScriptProgram));
	if (p == NULL)
	{
		ww_Free(context, offsets);
		ww_Free(context, maxStacks);
		ww_Free(context, depths);
		return NULL;
	}
	memset(p, 0, sizeof(*p));
	p->depths = depths;
	p->size = size;
	p->constantCount = l.constantCount;
	p->eventCount = l.eventCount;
	p->functionCount = l.functionCount;
	p->handlerCount = l.handlerCount;
	p->edgeCount = l.edgeCount;
	p->globalCount = l.globalCount;
	p->codeCount = l.codeCount;
	p->init = l.init;
	p->bytes = ww_Alloc(context, size);
	p->constants = ww_Alloc(context, sizeof(wwScriptConstant) * (l.constantCount + 1));
	p->events = ww_Alloc(context, sizeof(uint32_t) * (l.eventCount + 1));
	p->functions = ww_Alloc(context, sizeof(wwScriptFunction) * (l.functionCount + 1));
	p->handlers = ww_Alloc(context, sizeof(wwScriptHandler) * (l.handlerCount + 1));
	p->edges = ww_Alloc(context, sizeof(wwScriptEdge) * (l.edgeCount + 1));
	p->code = ww_Alloc(context, sizeof(uint32_t) * (l.codeCount + 1));
	p->lines = ww_Alloc(context, sizeof(uint32_t) * (l.codeCount + 1));
	if (!p->bytes || !p->constants || !p->events || !p->functions || !p->handlers || !p->edges || !p->code || !p->lines)
	{
		ww_Free(context, offsets);
		ww_Free(context, maxStacks);
		ww_ScriptFree(context, p);
		return NULL;
	}
	memcpy(p->bytes, b, size);
	uint64_t h = 0xcbf29ce484222325ull;
	for (uint32_t i = 0; i < size; ++i)
		h = (h ^ b[i]) * 0x100000001b3ull;
	p->hash = h;
	for (uint32_t i = 0; i < l.constantCount; ++i)
	{
		const uint8_t* c = p->bytes + offsets[i];
		wwScriptConstant* k = p->constants + i;
		k->isString = ww_ReadU32(c);
		if (k->isString)
		{
			k->length = ww_ReadU32(c + 4);
			k->chars = (const char*)c + 8;
			k->number = 0;
		}
		else
		{
			uint64_t bits = (uint64_t)ww_ReadU32(c + 4) | (uint64_t)ww_ReadU32(c + 8) << 32;
			memcpy(&k->number, &bits, 8);
			k->length = 0;
			k->chars = NULL;
		}
	}
	for (uint32_t i = 0; i < l.eventCount; ++i)
		p->events[i] = ww_ReadU32(b + l.eventOffset + 4 * i);
	for (uint32_t i = 0; i < l.functionCount; ++i)
	{
		const uint8_t* f = b + l.functionOffset + WW_SCRIPT_FUNCTION * i;
		wwScriptFunction* fn = p->functions + i;
		fn->codeStart = ww_ReadU32(f);
		fn->codeCount = ww_ReadU32(f + 4);
		fn->paramCount = ww_ReadU16(f + 8);
		fn->localCount = ww_ReadU16(f + 10);
		fn->name = ww_ReadU32(f + 12);
		fn->file = ww_ReadU32(f + 16);
		fn->maxStack = maxStacks[i];
	}
	for (uint32_t i = 0; i < l.handlerCount; ++i)
	{
		const uint8_t* h2 = b + l.handlerOffset + WW_SCRIPT_HANDLER * i;
		wwScriptHandler* hd = p->handlers + i;
		hd->kind = ww_ReadU32(h2);
		hd->arg = ww_ReadI32(h2 + 4);
		hd->function = ww_ReadU32(h2 + 8);
		hd->flags = ww_ReadU32(h2 + 12);
		hd->description = ww_ReadU32(h2 + 16);
	}
	for (uint32_t i = 0; i < l.edgeCount; ++i)
	{
		const uint8_t* e = b + l.edgeOffset + WW_SCRIPT_EDGE * i;
		p->edges[i] = (wwScriptEdge){ ww_ReadU32(e), ww_ReadU32(e + 4), ww_ReadI32(e + 8), ww_ReadI32(e + 12), ww_ReadI32(e + 16),
			ww_ReadI32(e + 20) };
	}
	for (uint32_t i = 0; i < l.codeCount; ++i)
	{
		p->code[i] = ww_ReadU32(b + l.codeOffset + 4 * i);
		p->lines[i] = ww_ReadU32(b + l.lineOffset + 4 * i);
	}
	if (l.globalNameOffset != 0)
	{
		p->globalNames = ww_Alloc(context, sizeof(uint32_t) * (l.globalCount + 1));
		if (p->globalNames == NULL)
		{
			ww_Free(context, offsets);
			ww_Free(context, maxStacks);
			ww_ScriptFree(context, p);
			return NULL;
		}
		for (uint32_t i = 0; i < l.globalCount; ++i)
			p->globalNames[i] = ww_ReadU32(b + l.globalNameOffset + 4 * i);
	}
	ww_Free(context, offsets);
	ww_Free(context, maxStacks);
	(void)sectorCount;
	if (!ww_ScriptFuse(context, p))
	{
		ww_ScriptFree(context, p);
		return NULL;
	}
	return p;
}
