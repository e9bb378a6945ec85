// lavapipe ends every loop of a subgroup, without a word, once the subgroup has run 65535
// loop iterations in all (measured: two loops of 40 000 ran 40 000 and 25 534 times). So each
// invocation spends from a budget, push.loopBudget: a share of that limit small enough that
// the subgroup's lanes together can never reach it, and practically unlimited on other
// devices. Every loop's condition starts with spend(), or its whole count is charged before it
// (spendAll), so the budget counts at least the iterations lavapipe counts. An invocation that
// runs out leaves every loop at once and flags its pixel RT_FLAG_LOOP_LIMIT; the host traces
// that pixel on the CPU, which has no such limit.
// The CPU twins (host/cpu/) therefore have no budget.
#ifndef RT_LOOP_BUDGET_GLSL
#define RT_LOOP_BUDGET_GLSL

uint loopBudget;

bool spend() {
    if (loopBudget == 0u) return false;
    --loopBudget;
    return true;
}

// A loop's whole count charged before it starts: its trips and the check that fails. The loop
// itself then has a trip count that every lane shares and no budget in its condition, so its
// lanes leave it together: the reference kernels without a tree, whose one-leaf walk such a
// loop replaced, trace a sixth faster on 22.3.6 (docs/performance.md, section 9). Such a loop
// is marked [[dont_unroll]]: unrolled, a body that tests a sphere compiles once a sphere.
bool spendAll(uint iterations) {
    if (loopBudget < iterations) {
        loopBudget = 0u;
        return false;
    }
    loopBudget -= iterations;
    return true;
}

bool outOfBudget() { return loopBudget == 0u; }

#endif
