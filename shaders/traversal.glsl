// Which spheres a ray must be tested against: all of them without a BVH, otherwise the leaves
// whose (grown) boxes its span meets, walked through the skip pointers with no stack; for a
// primary ray, where the scene has them, its cell's list instead. The CPU twin is
// host/cpu/traversal.h. The order leaves come in differs from the file's, so every caller breaks
// ties by the sphere's `order`, never by when it came.
#ifndef RT_TRAVERSAL_GLSL
#define RT_TRAVERSAL_GLSL

// Built with RT_WITHOUT_TREE for scenes with neither a tree nor primary cells (the default
// scene's three spheres): the walks' code is left out of the SPIR-V, where NODE_COUNT == 0 would
// only fold it away after lavapipe had translated it (variant.h's VariantRow::kernel picks the
// build; docs/performance.md, section 4).

// 1 / d, with a component of 0 replaced by +-1e-20 first: a slab test then never meets
// 0 * infinity, and the box still spans the whole axis for a ray parallel to it.
vec3 safeInverse(vec3 d) {
    const vec3 tiny = vec3(1e-20);
    return vec3(1.0) / mix(min(d, -tiny), max(d, tiny), greaterThanEqual(d, vec3(0.0)));
}

// What nextLeaf's box tests take of a ray's direction: 1 / d, worked out only where there is a
// tree to walk (without one nextLeaf tests no box). NODE_COUNT is a specialisation constant, so
// the branch is gone by the time lavapipe compiles the pipeline.
vec3 walkInverse(vec3 d) {
    if (NODE_COUNT == 0u) return vec3(0.0);
    return safeInverse(d);
}

// Where a ray (origin, 1 / direction) enters and leaves a box (lo, hi) grown by `margin`; it
// misses when entry > exit. Directions have no zero component (safeInverse above replaces
// one by a tiny value), so no 0 * infinity appears.
vec2 boxSpan(vec3 lo, vec3 hi, vec3 origin, vec3 inverseDir, float margin) {
    const vec3 a = (lo - vec3(margin) - origin) * inverseDir;
    const vec3 b = (hi + vec3(margin) - origin) * inverseDir;
    const vec3 near = min(a, b), far = max(a, b);
    return vec2(max(max(near.x, near.y), near.z), min(min(far.x, far.y), far.z));
}

// How far a ray's boxes are grown: `base`, plus `slope` times how far the box reaches from the
// ray's origin (at most `cap`). A ray whose direction is off by e strays from its line by e
// times the distance along it, so a box near the origin needs far less than the scene's extent.
// (No walk is grown by a slope above RT_WIDE_SLOPE: reference.glsl's closestHit doubts at once
// and walks float's own line instead.)
struct BoxGrowth {
    float base;
    float slope;
    float cap;
};

// Seed's boxes: exactly as the tree holds them.
BoxGrowth noGrowth() { return BoxGrowth(0.0, 0.0, 0.0); }

// The growth at the far end of any box: what the walk's own limits are widened by.
float widestMargin(BoxGrowth growth) {
    precise float margin = growth.base + growth.slope * growth.cap;
    return margin;
}

// A node's growth: the L1 distance from the origin to the box's farthest corner bounds |f| + r
// (f: the origin's offset from the centre) of every sphere inside it. Without a slope (seed's
// walk, a primary ray's) it is the constant base.
float nodeMargin(vec3 lo, vec3 hi, vec3 origin, BoxGrowth growth) {
    if (growth.slope == 0.0) return growth.base;
    const vec3 reach = max(abs(lo - origin), abs(hi - origin));
    precise float margin = growth.base + growth.slope * min(reach.x + reach.y + reach.z, growth.cap);
    return margin;
}

// Steps `node` to the next leaf whose box, grown by nodeMargin, the ray meets somewhere in
// [low, high]; false when the walk is over. Without a BVH the first call returns every sphere.
bool nextLeaf(inout uint node, vec3 origin, vec3 inverseDir, float low, float high,
              BoxGrowth growth, out uint first, out uint count) {
    if (NODE_COUNT == 0u) {
        first = 0u;
        count = SPHERE_COUNT;
        const bool more = node == 0u;
        node = 1u;
        return more;
    }
#ifndef RT_WITHOUT_TREE
    while (spend() && node < NODE_COUNT) {
        const GpuNode n = nodeAt(node);
        vec3 lo, hi;
        nodeBox(n, lo, hi);
        const vec2 span = boxSpan(lo, hi, origin, inverseDir, nodeMargin(lo, hi, origin, growth));
        const bool leaf = (n.link & RT_NODE_LEAF) != 0u;
        if (span.x > span.y || span.y < low || span.x > high) {
            node = leaf ? node + 1u : n.link;
        } else if (!leaf) {
            ++node;
        } else {
            first = leafFirst(n.link & ~RT_NODE_LEAF);
            count = leafCount(n.link);
            ++node;
            return true;
        }
    }
#endif
    first = 0u;
    count = 0u;
    return false;
}

// Primary rays' candidate lists (host/accel/primary_cells.h): the entries [entry, end) of the
// list of the cell that holds the ray's (x, y).
void cellList(vec3 origin, out uint entry, out uint end) {
#ifdef RT_WITHOUT_TREE
    entry = 0u;
    end = 0u;
#else
    const vec2 cell = floor((origin.xy + vec2(0.5)) / float(RT_CELL_SIZE));
    const uint x = uint(clamp(cell.x, 0.0, float(CELL_COLUMNS - 1u)));
    const uint y = uint(clamp(cell.y, 0.0, float(CELL_ROWS - 1u)));
    const uint c = y * CELL_COLUMNS + x;
    entry = cellAt(c).sphere;
    end = cellAt(c + 1u).sphere;
#endif
}

// The next sphere of a cell's list (as a leaf of one) whose box, grown by `margin`, starts no
// farther than `high` along a ray that runs along +z; false when none is left: the list holds
// the nearest box first, so every later box starts beyond too. As nextLeaf's box test along z.
bool nextCandidate(inout uint entry, uint end, float originZ, float margin, float high,
                   out uint first, out uint count) {
    first = 0u;
    count = 0u;
    if (entry >= end) return false;
    const GpuCellEntry e = cellAt(entry);
    if (e.nearZ - margin - originZ > high) return false;
    first = e.sphere;
    count = 1u;
    ++entry;
    return true;
}

// Shadow rays' candidate lists (host/accel/light_cells.h): the entries [entry, end) of the list
// of light `light`'s cell that holds `fromLight`, the direction from the light to the ray's
// origin. False where the scene has no lists, or the ray's margin is wider than they hold, or
// the origin is the light: the ray walks the tree then.
bool lightList(uint light, vec3 fromLight, float margin, out uint entry, out uint end) {
    entry = 0u;
    end = 0u;
#ifndef RT_WITHOUT_TREE
    if (LIGHT_CELLS == 0u || margin > LIGHT_MARGIN || fromLight == vec3(0.0)) return false;
    const uint c = LIGHT_TABLE + lightCellOf(light, fromLight, LIGHT_CELLS);
    entry = cellAt(c).sphere;
    end = cellAt(c + 1u).sphere;
    return true;
#else
    return false;
#endif
}

// The spheres a shadow ray to a light `reach` away (with its margins) must be tested against:
// its light's list where lightList gave one (`lists`, with its `end`), as far as the boxes lie
// within reach of the light; the tree (nextLeaf) otherwise.
bool nextBlockers(bool lists, inout uint node, uint end, float reach, vec3 origin,
                  vec3 inverseDir, float low, float high, BoxGrowth growth, out uint first,
                  out uint count) {
#ifndef RT_WITHOUT_TREE
    if (lists) return nextCandidate(node, end, 0.0, 0.0, reach, first, count);
#endif
    return nextLeaf(node, origin, inverseDir, low, high, growth, first, count);
}

// What a closest-hit query walks: a primary ray its cell's list where the scene has lists
// (`cells`, with cellList's `end`), any other ray the tree (nextLeaf).
bool nextSpheres(bool cells, inout uint node, uint end, vec3 origin, vec3 inverseDir, float low,
                 float high, BoxGrowth growth, out uint first, out uint count) {
#ifndef RT_WITHOUT_TREE
    if (cells) return nextCandidate(node, end, origin.z, widestMargin(growth), high, first, count);
#endif
    return nextLeaf(node, origin, inverseDir, low, high, growth, first, count);
}

#endif
