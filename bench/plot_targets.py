"""The targets of issues 12 (the compute path wins) and 13 (auto at the price of float), met or
not, from raytrace-bench's rows (best from `--plan targets`, scripts/bench-lavapipes); and auto
against seed and robust on every scene. bench/plot.py writes both tables: each target per
results file (one driver's: one run, or each case's median round of several from
bench/merge_rounds.py; its figures measured side by side), the auto table over
the files' rows merged (a gpu peer per driver)."""

import re

BACKENDS = ("gpu", "cpu")
METHODS = ("seed", "robust", "double", "auto")
# The groups whose 1-spp rows are benchmark scenes (issue 12 says "every benchmark scene"), and
# the stress scenes issue 13 adds; never the one-thread cases, the references or the sweeps.
BENCHMARK_GROUPS = ("default-scene", "accuracy", "spheres", "pixels")
STRESS_GROUP = "stress"
DENSE = (512, 4096)  # the random scenes issues 12 and 13 name; smaller plans use their smallest and largest


def backend(peer):
    """ "gpu" of "gpu (Mesa 25.0.7)", else the peer."""
    return peer.split(" (")[0]


def one_sample(rows, groups=BENCHMARK_GROUPS + (STRESS_GROUP,)):
    """{(scene, peer, method): row} of the 1-spp cases with the acceleration the renderer picks."""
    found = {}
    for r in rows:
        if r["group"] in groups and r["spp"] == "1" and r["accel"] in ("auto", "own"):
            found.setdefault((r["scene"], r["peer"], r["method"]), r)
    return found


def scenes_of(rows, groups):
    return list(dict.fromkeys(r["scene"] for r in rows if r["group"] in groups and r["spp"] == "1"))


def dense_pair(rows):
    """(small, large) scene names of the spheres group: 512 and 4096 spheres where measured."""
    counts = {int(r["spheres"]): r["scene"] for r in rows if r["group"] == "spheres" and r["spp"] == "1"}
    if len(counts) < 2:
        return None
    small = DENSE[0] if DENSE[0] in counts else min(counts)
    large = DENSE[1] if DENSE[1] in counts else max(counts)
    return counts[small], counts[large]


def ms(found, scene, peer, method):
    r = found.get((scene, peer, method))
    return r["median_ms"] if r else None


def worst(ratios):
    """(ratio, what) of the largest ratio, None where nothing was measured."""
    ratios = [(value, what) for value, what in ratios if value is not None]
    return max(ratios) if ratios else None


def faster(found):
    """Met where the worst ratio of times is below 1."""
    return "not measured" if found is None else ("met" if found[0] < 1 else "not met")


def ratio(a, b):
    return a / b if a is not None and b else None


def auto_over_seed(found, scene, peer):
    """auto ÷ seed on one backend: the auto case's own ratio where it rendered in turn with seed
    there (versus_ratio, render for render), else (an older results file) the ratio of the two
    cases' medians."""
    r = found.get((scene, peer, "auto"))
    if (r and r.get("versus_peer") == backend(peer) and r.get("versus_method") == "seed"
            and r.get("versus_ratio")):
        return r["versus_ratio"]
    return ratio(ms(found, scene, peer, "auto"), ms(found, scene, peer, "seed"))


def in_turn_with_seed(found):
    """Whether every auto case of these rows rendered in turn with seed."""
    autos = [r for (_, _, method), r in found.items() if method == "auto"]
    return bool(autos) and all(r.get("versus_method") == "seed" and r.get("versus_ratio") for r in autos)


def ratio_text(found):
    return "not measured" if found is None else f"{found[0]:.2f} ({found[1]})"


# Each target: (number, what it asks, figure and verdict of one results file's rows).

def target_gpu_beats_cpu(rows):
    found = one_sample(rows, BENCHMARK_GROUPS)
    ratios = [(ratio(ms(found, s, "gpu", m), ms(found, s, "cpu", m)), f"{s} {m}")
              for s in scenes_of(rows, BENCHMARK_GROUPS) for m in METHODS]
    w = worst(ratios)
    measured = [v for v, _ in ratios if v is not None]
    figure = f"worst gpu ÷ cpu {ratio_text(w)}; {sum(v < 1 for v in measured)} of {len(measured)} cases faster"
    return figure, faster(w)


def target_gpu_beats_embree(rows):
    found, pair = one_sample(rows), dense_pair(rows)
    if not pair:
        return "not measured", "not measured"
    ratios, parts = [], []
    for scene in pair:
        embrees = [t for t in (ms(found, scene, p, "own") for p in ("embree", "embree-single")) if t]
        for m in ("seed", "auto"):
            value = ratio(ms(found, scene, "gpu", m), min(embrees) if embrees else None)
            ratios.append((value, f"{scene} {m}"))
            parts.append(f"{scene} {m} {'–' if value is None else f'{value:.2f}'}")
    return "gpu ÷ best Embree: " + ", ".join(parts), faster(worst(ratios))


def target_tutorial_and_scaling(rows):
    found, pair = one_sample(rows), dense_pair(rows)
    if not pair:
        return "not measured", "not measured"
    small, large = pair
    tutorial = ms(found, small, "tutorial", "own")
    speedups = {p: ratio(tutorial, ms(found, small, p, "auto")) for p in BACKENDS}
    growth = [(ratio(ms(found, large, p, m), ms(found, small, p, m)), f"{p} {m}") for p in BACKENDS for m in METHODS]
    w = worst(growth)
    others = ", ".join(f"{p} {ratio(ms(found, large, p, 'own'), ms(found, small, p, 'own')):.2f}"
                       for p in ("embree", "embree-single", "tutorial")
                       if ratio(ms(found, large, p, "own"), ms(found, small, p, "own")))
    speedup = ", ".join(f"{p} {'–' if v is None else f'{v:.1f}×'}" for p, v in speedups.items())
    figure = (f"tutorial ÷ auto at {small}: {speedup}; {large} ÷ {small}: worst {ratio_text(w)}"
              + (f" (peers: {others})" if others else ""))
    if speedups["gpu"] is None or w is None:
        return figure, "not measured"
    return figure, "met" if speedups["gpu"] >= 5 and w[0] <= 2 else "not met"


def target_samples_cost(rows):
    """16 spp against 16 times one sample; adaptive against its rays times one sample.
    Its rays are every ray it traces, primary, reflected and shadow (the cpu twin's
    rays_traced, raytrace-bench's rays_traced column; the gpu traces the very same rays, so the
    twin's count serves both), over the 1-spp case's: the samples adaptive sampling adds lie on
    edges, where a sample's rays bounce and cast shadows more than the image's average sample,
    so a count of samples alone would weigh each at the average's cost. The figure also gives
    each adaptive case a sample (its samples over the 1-spp case's, the measure before the twin
    counted its rays), and the gpu's adaptive cost over the cpu twin's, what the gpu's
    machinery and lanes add beyond what those rays cost. Where a results file has no ray count
    (an older raytrace-bench), adaptive is weighed by its samples and the figure says so."""
    found = one_sample(rows, BENCHMARK_GROUPS)
    rays_of = {(r["scene"], r["method"], r["spp"]): r["rays_traced"]
               for r in rows if backend(r["peer"]) == "cpu" and r.get("rays_traced")
               and (r["group"] == "samples" or (r["spp"] == "1" and r["accel"] in ("auto", "own")))}
    parts, gpu, costs, beyond, by_samples = [], [], {}, [], False
    for r in (r for r in rows if r["group"] == "samples"):
        one = found.get((r["scene"], r["peer"], r["method"]))
        if not one:
            continue
        if r["spp"] == "adaptive":
            per_sample = r["median_ms"] / (r["rays_per_pixel"] / one["rays_per_pixel"] * one["median_ms"])
            traced, traced_one = rays_of.get((r["scene"], r["method"], "adaptive")), rays_of.get((r["scene"], r["method"], "1"))
            if traced and traced_one:
                cost = r["median_ms"] / (traced / traced_one * one["median_ms"])
                what = f"adaptive {cost:.2f} ({per_sample:.2f} a sample)"
            else:
                cost, by_samples = per_sample, True
                what = f"adaptive {cost:.2f} (by samples)"
            limit = 1.5
            costs[(r["scene"], backend(r["peer"]), r["method"])] = cost
        else:
            cost = r["median_ms"] / (float(r["spp"]) * one["median_ms"])
            limit, what = 1, f"{r['spp']} spp {cost:.2f}"
        parts.append(f"{r['peer']} {r['method']} {what}")
        if backend(r["peer"]) == "gpu":
            gpu.append(cost <= limit)
    for (scene, peer, method), cost in costs.items():
        twin = costs.get((scene, "cpu", method))
        if peer == "gpu" and twin:
            beyond.append(f"{method} {cost / twin:.2f}")
    if not parts:
        return "not measured", "not measured"
    figure = ("time ÷ (samples × 1 spp) ≤ 1 for N spp; adaptive: time ÷ (its rays × 1 spp) ≤ 1.5, "
              "its rays primary, reflected and shadow over the 1-spp case's: " + ", ".join(parts))
    if by_samples:
        figure += " (no ray count in this file: adaptive weighed by its samples)"
    if beyond:
        figure += "; gpu adaptive ÷ cpu twin's (the same rays): " + ", ".join(beyond)
    return figure, "met" if gpu and all(gpu) else ("not met" if gpu else "not measured")


def target_beats_tutorial(rows):
    found = one_sample(rows, BENCHMARK_GROUPS)
    scenes = [s for s in scenes_of(rows, BENCHMARK_GROUPS) if ms(found, s, "tutorial", "own")]
    versus = worst((ratio(ms(found, s, p, m), ms(found, s, "tutorial", "own")), f"{s} {p} {m}")
                   for s in scenes for p in BACKENDS for m in ("seed", "auto"))
    # Each method's worst apart: the twin's own per-ray cost (seed) and the default method's.
    # A one-thread case rendered in turn with the tutorial (versus_ratio, render for render)
    # gives that ratio; an older results file's, the ratio of the two cases' medians.
    def alone_ratio(r):
        if r.get("versus_peer") == "tutorial" and r.get("versus_ratio"):
            return r["versus_ratio"]
        return ratio(r["median_ms"], ms(found, r["scene"], "tutorial", "own"))
    one_thread = [r for r in rows if r["group"] == "one-thread"]
    alone_of = {m: worst((alone_ratio(r), r["scene"]) for r in one_thread if r["method"] == m)
                for m in ("seed", "auto")}
    alone = worst((w[0], f"{w[1]} {m}") for m, w in alone_of.items() if w)
    in_turn = bool(one_thread) and all(r.get("versus_ratio") for r in one_thread)
    figure = (f"worst backend ÷ tutorial (seed, auto): {ratio_text(versus)}; "
              f"cpu on 1 thread ÷ tutorial{' (rendered in turn)' if in_turn else ''}, worst: "
              f"seed {ratio_text(alone_of['seed'])}, auto {ratio_text(alone_of['auto'])}")
    if versus is None or alone is None:
        return figure, "not measured"
    return figure, "met" if versus[0] < 1 and alone[0] <= 1.2 else "not met"


def target_auto_time(rows):
    found, pair = one_sample(rows), dense_pair(rows)
    scenes = scenes_of(rows, BENCHMARK_GROUPS + (STRESS_GROUP,))
    ratios = [(value, f"{s} {p}") for s in scenes for p in BACKENDS
              if (value := auto_over_seed(found, s, p)) is not None]
    versus_seed = worst(ratios)
    growth = worst((ratio(ms(found, pair[1], p, m), ms(found, pair[0], p, m)), f"{p} {m}")
                   for p in BACKENDS for m in ("auto", "robust")) if pair else None
    within, measured = sum(1 for value, _ in ratios if value <= 1.3), len(ratios)
    in_turn = " (rendered in turn)" if in_turn_with_seed(found) else ""
    figure = (f"auto ÷ seed{in_turn}: worst {ratio_text(versus_seed)}, {within} of {measured} cases within 1.3; "
              f"{pair[1] if pair else '4096'} ÷ {pair[0] if pair else '512'}: worst {ratio_text(growth)}")
    if versus_seed is None or growth is None:
        return figure, "not measured"
    return figure, "met" if versus_seed[0] <= 1.3 and growth[0] <= 2 else "not met"


def target_auto_doubt(rows):
    """Pixels auto traces in double: at most 10 times those robust gets wrong on each stress
    scene, at most 1 % on the dense ones; and auto's pixels more than a step off double."""
    found = one_sample(rows)
    stress, worst_share, bad_auto = [], None, 0
    for s in scenes_of(rows, (STRESS_GROUP,)):
        auto, robust = found.get((s, "cpu", "auto")), found.get((s, "cpu", "robust"))
        if not auto or not robust or auto["retraced_pixels"] is None or robust["num_bad_fraction"] is None:
            continue
        pixels = auto["width"] * auto["height"]
        wrong = robust["num_bad_fraction"] * pixels
        stress.append((auto["retraced_pixels"] / max(wrong, 1), s))
        bad_auto += round((auto["num_bad_fraction"] or 0) * pixels)
    pair = dense_pair(rows) or ()
    for s in pair:
        auto = found.get((s, "cpu", "auto"))
        if auto and auto["retraced_pixels"] is not None:
            share = auto["retraced_pixels"] / (auto["width"] * auto["height"])
            worst_share = max(worst_share or (0, ""), (share, s))
    w = worst(stress)
    figure = (f"stress: retraced ÷ max(1, robust's bad pixels) worst {ratio_text(w)}; dense: "
              f"{'not measured' if worst_share is None else f'{100 * worst_share[0]:.2f} % ({worst_share[1]})'}"
              f"; auto's pixels > 1 step off double on the stress scenes (cpu): "
              f"{bad_auto if stress else 'not measured'}")
    if w is None or worst_share is None:
        return figure, "not measured"
    return figure, "met" if w[0] <= 10 and worst_share[0] <= 0.01 and bad_auto == 0 else "not met"


TARGETS = [
    ("12.1", "gpu faster than cpu, every method and benchmark scene, 1 spp", target_gpu_beats_cpu),
    ("12.2", "gpu faster than the best Embree peer at 512 and 4096 spheres, seed and auto", target_gpu_beats_embree),
    ("12.3", "auto ≥ 5 × the tutorial at 512; 4096 ≤ 2 × 512 for every method", target_tutorial_and_scaling),
    ("12.4", "gpu: 16 spp ≤ 16 × one sample; adaptive ≤ 1.5 × its rays", target_samples_cost),
    ("12.5", "both backends faster than the tutorial; cpu on 1 thread ≤ 1.2 × the tutorial", target_beats_tutorial),
    ("12.6", "default scene, whole process, warm, gpu ≤ 60 ms",
     lambda rows: ("not measured by raytrace-bench: `scripts/measure-startup` (docs/performance.md, section 5)", "see there")),
    ("12.7", "real GPU: 3840 × 2160, 512 spheres < 16 ms",
     lambda rows: ("no GPU here; expected 4 to 20 ms for seed (docs/performance.md, section 9)", "—")),
    ("13 time", "auto ≤ 1.3 × seed on every scene, both backends; 4096 ≤ 2 × 512 for auto and robust", target_auto_time),
    ("13 doubt", "retraced ≤ 10 × robust's bad pixels (stress), ≤ 1 % (dense); auto 0 pixels > 1 step off", target_auto_doubt),
]


def driver_label(rows):
    """What tells one results file from the others: its gpu's driver and vector width."""
    gpu = next((r for r in rows if backend(r["peer"]) == "gpu"), rows[0])
    found = re.search(r"Mesa \d+(\.\d+)*", gpu["driver"])
    bits = re.search(r"\d+ bits", gpu["device"])
    return (found.group(0) if found else gpu["driver"]) + (f", {bits.group(0)}" if bits else "")


def targets_table(runs):
    labels = [driver_label(rows) for rows in runs]
    lines = ["### Targets (issues 12 and 13)", "",
             f"Each figure from one driver's results file: one run, or each case's median round of "
             f"several (`bench/merge_rounds.py`) (plan `{runs[0][0]['plan']}`, "
             f"{runs[0][0]['host_cpu']}, {int(runs[0][0]['host_threads'])} threads, first case "
             f"{runs[0][0]['date']}); ratios of median trace times at 1 spp unless said.", "",
             "| target | asks | " + " | ".join(f"{label} | met?" for label in labels) + " |",
             "|---|---|" + "---|---|" * len(runs)]
    for number, asks, measure in TARGETS:
        cells = []
        for rows in runs:
            figure, met = measure(rows)
            cells += [figure, f"**{met}**" if met in ("met", "not met") else met]
        lines.append(f"| {number} | {asks} | " + " | ".join(cells) + " |")
    return lines


def time_cell(value):
    """Milliseconds to 3 significant figures, whole ones from 100 on."""
    return "" if value is None else (f"{value:.0f}" if value >= 100 else f"{value:.3g}")


def auto_table(rows):
    """Every scene's 1-spp times of seed, robust, double and auto on each backend peer, auto's
    ratios, its share of pixels traced in double and its pixels more than a step off double."""
    found = one_sample(rows)
    peers = list(dict.fromkeys(r["peer"] for r in rows if backend(r["peer"]) in BACKENDS))
    lines = ["", "### auto against seed and robust (1 spp)", "",
             "| scene | peer | seed ms | robust ms | double ms | auto ms | auto ÷ seed | auto ÷ robust | "
             "traced in double % | auto's pixels > 1 step off double |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    if in_turn_with_seed(found):
        lines[3:3] = ["auto ÷ seed: render for render, each auto render after a seed render on the "
                      "same backend (the median of their ratios), not the ratio of the two medians.", ""]
    for scene in scenes_of(rows, BENCHMARK_GROUPS + (STRESS_GROUP,)):
        for peer in peers:
            times = [ms(found, scene, peer, m) for m in METHODS]
            if times[3] is None:
                continue
            auto = found[(scene, peer, "auto")]
            pixels = auto["width"] * auto["height"]
            retraced = auto.get("retraced_pixels")
            bad = auto["num_bad_fraction"]
            cells = [time_cell(t) for t in times]
            cells += ["" if r is None else f"{r:.2f}"
                      for r in (auto_over_seed(found, scene, peer), ratio(times[3], times[1]))]
            cells += ["" if retraced is None else f"{100 * retraced / pixels:.2f}",
                      "" if bad is None else f"{round(bad * pixels)}"]
            lines.append(f"| {scene} | {peer} | " + " | ".join(cells) + " |")
    return lines


def tables(runs, merged):
    """The targets table per results file, then auto's table over the merged rows."""
    return "\n".join(targets_table(runs) + auto_table(merged)) + "\n"
