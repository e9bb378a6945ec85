// lavapipe ends every loop of a subgroup, without a word, once the subgroup has run 65535
// loop iterations in all (measured: two loops of 40 000 ran 40 000 and 25 534 times). So each
// invocation spends from a budget, push.loopBudget: a share of that limit small enough that
// the subgroup's lanes together can never reach it, and practically unlimited on other
// devices. Every loop's condition starts with spend(), so the budget counts exactly the
// iterations lavapipe counts. An invocation that runs out leaves every loop at once and flags
// its pixel RT_FLAG_LOOP_LIMIT; the host traces that pixel on the CPU, which has no such limit.
// The CPU twins (host/cpu/) therefore have no budget.
#ifndef RT_LOOP_BUDGET_GLSL
#define RT_LOOP_BUDGET_GLSL

uint loopBudget;

bool spend() {
    if (loopBudget == 0u) return false;
    --loopBudget;
    return true;
}

bool outOfBudget() { return loopBudget == 0u; }

#endif
