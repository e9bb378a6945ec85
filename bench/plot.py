#!/usr/bin/python3
"""Charts and tables from raytrace-bench's results.csv.

    bench/plot.py DIR/results.csv [MORE.csv ...] --out DIR [--markdown docs/benchmarks.md]

writes, in DIR, speed_accuracy, scaling and peer_ratio as .png and .svg (each where the plan
has its rows), and the tables as tables.md: the plan's tables, then issues 12 and 13's targets
and auto against seed and robust (bench/plot_targets.py); with --markdown, they replace instead
what stands between the markers <!-- tables:begin --> and <!-- tables:end -->, and
<!-- targets:begin --> and <!-- targets:end -->, in that file (--blocks: only those named).
Several CSVs (runs on two drivers, say: raytrace-bench --driver) are charted side by side: a
peer whose driver or device differs between them is named by it, "gpu (Mesa 25.0.7)"; a peer
measured alike in several files keeps the first file's rows.
Exit codes: 0 done, 2 bad input (a missing file or column, a value that is not a number).
"""

import argparse
import csv
import math
import os
import re
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the backend)
import matplotlib.ticker  # noqa: E402

import plot_targets  # noqa: E402  (bench/plot_targets.py, beside this file)

# The targets drawn on the speed-against-accuracy chart (docs/benchmarks.md says why):
# numerical, the accuracy issue's: at most 0.01 % of pixels more than one step from the
# reference method with the same samples; sampling: a PSNR of at least 50 dB against the
# converged image (an RMS error of 0.8 steps). Adaptive sampling's default threshold is the
# largest that meets the sampling target on both headline scenes.
NUMERICAL_TARGET = 1e-4
SAMPLING_TARGET_PSNR = 50.0
FLOOR = 1e-6  # where a bad-pixel fraction of 0 is drawn on a log axis

NUMBERS = {"width", "height", "spheres", "median_ms", "min_ms", "max_ms", "wall_median_ms",
           "setup_ms", "pipeline_ms", "first_dispatch_ms", "rays_per_pixel", "refined_pixels",
           "runs", "load_average", "host_threads", "primary_rays", "fma_per_s"}
OPTIONAL_NUMBERS = {"threshold", "threads", "reference_spp", "num_bad_fraction", "num_max_step",
                    "num_psnr_db", "bad_fraction", "max_step", "psnr_db", "sphere_tests"}
# Columns that later versions of raytrace-bench added: an older CSV without them still reads.
LATER_NUMBERS = {"build_ms", "retraced_pixels", "rays_traced", "versus_ratio"}
TEXT = {"plan", "date", "commit", "host_cpu", "group", "scene", "peer", "device", "driver",
        "method", "accel", "reference_method", "spp"}
# A ray-sphere test (the tutorial's hitSphere: a difference, two dot products, a square and a
# compare) is about 9 floating-point operations, each at most one FMA slot: the ceiling for
# sphere tests a second is the machine's FMA rate over this (bench/fma_ceiling.h).
OPERATIONS_PER_TEST = 9
PEER_TABLE_SPHERES = (64, 512, 4096)


class InputError(Exception):
    pass


def read_results(path):
    try:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = sorted((NUMBERS | OPTIONAL_NUMBERS | TEXT) - set(reader.fieldnames or []))
            if missing:
                raise InputError(f"{path}:1: missing column(s) {', '.join(missing)}")
            rows = []
            for row in reader:
                line = reader.line_num
                for name in NUMBERS | OPTIONAL_NUMBERS | LATER_NUMBERS:
                    text = row.get(name)
                    if text in ("", None) and name in OPTIONAL_NUMBERS | LATER_NUMBERS:
                        row[name] = None
                        continue
                    try:
                        row[name] = float(text)
                    except (TypeError, ValueError):
                        raise InputError(f"{path}:{line}: {name} '{text}' is not a number")
                if row["median_ms"] <= 0:
                    raise InputError(f"{path}:{line}: median_ms must be above 0")
                rows.append(row)
    except OSError as error:
        raise InputError(f"{path}: {error.strerror}")
    if not rows:
        raise InputError(f"{path}: no measurements")
    return rows


def short_driver(row):
    """ "Mesa 25.0.7" of "llvmpipe Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)", else the whole name."""
    found = re.search(r"Mesa \d+(\.\d+)*", row["driver"])
    return found.group(0) if found else row["driver"]


def vector_bits(row):
    """ "512 bits" of "llvmpipe (LLVM 15.0.6, 512 bits)": LP_NATIVE_VECTOR_WIDTH shows there."""
    found = re.search(r"\d+ bits", row["device"])
    return found.group(0) if found else row["device"]


def merge(runs):
    """One list of rows from several files' rows: a peer whose driver or device differs
    between the files is renamed "peer (driver[, N bits])"; a case measured again by the same
    peer on the same driver keeps the first file's row."""
    if len(runs) == 1:
        return runs[0]
    drivers, devices = defaultdict(set), defaultdict(set)
    for rows in runs:
        for r in rows:
            if r["group"] == "one-thread":  # its device names its own thread count, by design
                continue
            drivers[r["peer"]].add(r["driver"])
            devices[r["peer"]].add(r["device"])
    merged, seen = [], set()
    for rows in runs:
        for r in rows:
            peer = r["peer"]
            parts = ([short_driver(r)] if len(drivers[peer]) > 1 else []) + \
                    ([vector_bits(r)] if len(devices[peer]) > 1 else [])
            if parts:
                r = dict(r, peer=f"{peer} ({', '.join(parts)})")
            key = (r["peer"], r["group"], r["scene"], r["width"], r["height"], r["method"], r["accel"],
                   r["spp"], r["threshold"])
            if key not in seen:
                seen.add(key)
                merged.append(r)
    return merged


def is_gpu(row):
    return row["peer"] == "gpu" or row["peer"].startswith("gpu (")


def title(rows, what):
    gpus = list(dict.fromkeys((r["device"], r["driver"]) for r in rows if is_gpu(r))) or \
        [(rows[0]["device"], rows[0]["driver"])]
    if len(gpus) == 1:
        gpu = f"{gpus[0][0]} · {gpus[0][1]}"
    else:  # two drivers side by side: their short names
        gpu = " | ".join(f"{short_driver({'driver': driver})}, {vector_bits({'device': device})}"
                         for device, driver in gpus)
    return (f"{what}\n{gpu}\n{rows[0]['host_cpu']} "
            f"({int(rows[0]['host_threads'])} threads) · {rows[0]['date'][:10]} · commit {rows[0]['commit']}")


def series_name(row):
    if row["method"] == "own":
        return row["peer"]
    accel = "" if row["accel"] == "auto" else f" accel {row['accel']}"
    return f"{row['peer']} {row['method']}{accel}"


def spp_label(row):
    return "adaptive" if row["spp"] == "adaptive" else f"{row['spp']} spp"


def pareto(points):
    """The points no other point beats on both time and error (lower is better for both)."""
    front, best = [], math.inf
    for t, e in sorted(points):
        if e < best:
            front.append((t, e))
            best = e
    return front


MARKERS = {"1": "o", "4": "s", "9": "P", "16": "D", "64": "^", "256": "v", "1024": "X"}


def marker(row):
    return "*" if row["spp"] == "adaptive" else MARKERS.get(row["spp"], "o")


def colours(names):
    cycle = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    return {name: cycle[i % len(cycle)] for i, name in enumerate(sorted(names))}


def skipped(name, why):
    """A plan without the rows a chart needs (the targets plan has no accuracy group): no chart,
    and a line saying so."""
    print(f"plot.py: {why}: no {name} chart", file=sys.stderr)
    return False


def save(figure, out, name):
    for extension in ("png", "svg"):
        figure.savefig(os.path.join(out, f"{name}.{extension}"), dpi=110,
                       metadata={"Date": None} if extension == "svg" else None)
    plt.close(figure)


def method_key(row):
    """What colours a point: the method, or for another ray tracer its name; with two drivers
    the method and the driver."""
    if row["method"] == "own":
        return row["peer"]
    named = row["peer"].find(" (")
    return row["method"] + (row["peer"][named:] if named >= 0 else "")


def speed_accuracy(rows, out):
    accuracy = [r for r in rows if r["group"] == "accuracy" and r["bad_fraction"] is not None]
    sweep = [r for r in rows if r["group"] == "threshold" and r["bad_fraction"] is not None]
    scenes = list(dict.fromkeys(r["scene"] for r in accuracy))
    if not scenes:
        return skipped("speed_accuracy", "no rows of group 'accuracy' with errors")
    colour = colours({method_key(r) for r in accuracy})
    panels = [("bad_fraction", "pixels > 1 step from the converged image", True, None),
              ("psnr_db", "PSNR against the converged image (dB)", False, SAMPLING_TARGET_PSNR),
              ("num_bad_fraction", "pixels > 1 step from the reference method,\nsame samples",
               True, NUMERICAL_TARGET)]
    figure, axes = plt.subplots(len(panels), len(scenes), figsize=(max(12, 6.5 * len(scenes)), 13),
                                squeeze=False)
    for column, scene in enumerate(scenes):
        here = [r for r in accuracy if r["scene"] == scene]
        for row_index, (key, label, log, target) in enumerate(panels):
            ax = axes[row_index][column]

            def value(r):
                v = r[key]
                if log:
                    return max(v, FLOOR)
                return min(v, 150.0)  # an identical image's PSNR is infinite: draw it at the top

            # Colour: the method; marker: the sampling; filled: cpu, hollow: gpu.
            for r in here:
                c = colour[method_key(r)]
                ax.scatter(r["median_ms"], value(r), marker=marker(r), s=110 if r["spp"] == "adaptive" else 45,
                           facecolors="none" if is_gpu(r) else c, edgecolors=c,
                           linewidths=1.5, zorder=3)
                if r["method"] == "auto":
                    ax.annotate("auto", (r["median_ms"], value(r)), textcoords="offset points",
                                xytext=(5, 3), fontsize=7, color=c)
            if key != "num_bad_fraction":
                for method in (m for m in colour if any(r["method"] == m for r in sweep)):
                    swept = sorted((r for r in sweep if r["scene"] == scene and r["method"] == method),
                                   key=lambda r: r["threshold"])
                    ax.plot([r["median_ms"] for r in swept], [value(r) for r in swept], ":",
                            color=colour[method], linewidth=1, zorder=2)
                    for r in swept:
                        ax.annotate(f"{r['threshold']:g}", (r["median_ms"], value(r)), fontsize=6,
                                    color=colour[method], textcoords="offset points", xytext=(-4, -9))
            sign = 1 if log else -1  # PSNR: higher is better
            front = pareto([(r["median_ms"], sign * value(r)) for r in here])
            ax.step([t for t, _ in front], [sign * e for _, e in front], where="post", color="black",
                    linewidth=1, alpha=0.6, label="Pareto front", zorder=2)
            if target is not None:
                ax.axhline(target, color="red", linestyle="--", linewidth=1, label="target")
            ax.set_xscale("log")
            if log:
                ax.set_yscale("log")
                ax.set_ylim(FLOOR / 2, 1)
            ax.set_xlabel("render time (ms, median; GPU timestamps on the GPU)")
            ax.set_ylabel(label)
            if row_index == 0:
                first = here[0]
                ax.set_title(f"{scene}: {int(first['width'])}×{int(first['height'])}, "
                             f"{int(first['spheres'])} spheres")
            ax.grid(True, which="both", alpha=0.25)
    handles = [plt.Line2D([], [], color=c, marker="s", linestyle="", label=n) for n, c in colour.items()]
    handles += [plt.Line2D([], [], color="black", marker="o", linestyle="", label="cpu, tutorial, embree"),
                plt.Line2D([], [], color="black", marker="o", markerfacecolor="none", linestyle="",
                           label="gpu")]
    handles += [plt.Line2D([], [], color="black", marker=m, markerfacecolor="none", linestyle="",
                           label=f"{s} spp")
                for s, m in MARKERS.items() if any(r["spp"] == s for r in accuracy)]
    handles += [plt.Line2D([], [], color="black", marker="*", markerfacecolor="none", markersize=10,
                           linestyle="", label="adaptive"),
                plt.Line2D([], [], color="black", alpha=0.6, label="Pareto front"),
                plt.Line2D([], [], color="black", linestyle=":", label="adaptive's threshold swept (cpu)"),
                plt.Line2D([], [], color="red", linestyle="--", label="target")]
    figure.legend(handles=handles, loc="lower center", ncol=6, fontsize=8)
    reference = accuracy[0]
    figure.suptitle(title(rows, f"Speed against accuracy (errors against {reference['reference_method']} "
                                f"at {int(reference['reference_spp'])} spp on the cpu; 0 drawn at {FLOOR:g})"),
                    fontsize=10)
    figure.tight_layout(rect=(0, 0.07, 1, 0.93))
    save(figure, out, "speed_accuracy")


def shown_in_scaling(group, row):
    """Sphere counts: the default method (with each acceleration) and seed, beside the other
    ray tracers; image sizes: every method."""
    if group != "spheres" or row["method"] == "own":
        return True
    return row["method"] == "auto" or (row["method"] == "seed" and row["accel"] == "auto")


def scaling(rows, out):
    groups = [("spheres", "spheres", lambda r: r["spheres"], "number of spheres"),
              ("pixels", "pixels", lambda r: r["width"] * r["height"], "pixels (width × height)")]
    present = [g for g in groups if any(r["group"] == g[0] for r in rows)]
    if not present:
        return skipped("scaling", "no rows of group 'spheres' or 'pixels'")
    figure, axes = plt.subplots(1, len(present), figsize=(6.5 * len(present), 5.2), squeeze=False)
    for ax, (group, _, x_of, x_label) in zip(axes[0], present):
        here = [r for r in rows if r["group"] == group and shown_in_scaling(group, r)]
        colour = colours({series_name(r) for r in here})
        for name in sorted({series_name(r) for r in here}):
            points = sorted((x_of(r), r["median_ms"]) for r in here if series_name(r) == name)
            xs, ys = zip(*points)
            ax.plot(xs, ys, "o-", color=colour[name], label=name)
            # Linear cost through the largest case: what the smaller ones would take if time
            # were proportional to the work.
            ax.plot(xs, [ys[-1] * x / xs[-1] for x in xs], "--", color=colour[name], alpha=0.5,
                    linewidth=1)
        ax.set_xscale("log")
        ax.set_yscale("log")
        first = here[0]
        if group == "pixels":
            sizes = sorted({(r["width"] * r["height"], f"{int(r['width'])}×{int(r['height'])}") for r in here})
            ax.set_xticks([s for s, _ in sizes], [t for _, t in sizes], rotation=30, fontsize=7)
            ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
            ax.set_title(f"time against image size, {int(first['spheres'])} spheres, 1 spp")
        else:
            ax.set_title(f"time against sphere count, {int(first['width'])}×{int(first['height'])}, 1 spp")
        ax.set_xlabel(x_label)
        ax.set_ylabel("render time (ms, median)")
        ax.grid(True, which="both", alpha=0.25)
        ax.plot([], [], "--", color="grey", label="linear (through the largest)")
        ax.legend(fontsize=8)
    figure.suptitle(title(rows, "Scaling (random scenes, seed 1)"), fontsize=10)
    figure.tight_layout(rect=(0, 0, 1, 0.88))
    save(figure, out, "scaling")


def ratio_rows(rows):
    """(label, gpu ms / cpu ms, spp) for every case measured on both peers."""
    by_case = defaultdict(dict)
    for r in rows:
        if r["group"] in ("reference", "threshold", "one-thread"):
            continue
        by_case[(r["scene"], r["method"], r["accel"], r["spp"])][r["peer"]] = r["median_ms"]
    result = []
    for (scene, method, accel, spp), peers in by_case.items():
        if "cpu" not in peers:
            continue
        for gpu in sorted(p for p in peers if p == "gpu" or p.startswith("gpu (")):
            what = f"{scene} {method}" + ("" if accel == "auto" else f" accel {accel}")
            label = f"{what} {spp} spp" if spp != "adaptive" else f"{what} adaptive"
            result.append((label + ("" if gpu == "gpu" else gpu[3:]), peers[gpu] / peers["cpu"], spp))
    return result


def peer_ratio(rows, out):
    bars = ratio_rows(rows)
    if not bars:
        return skipped("peer_ratio", "no case measured on both gpu and cpu")
    figure, ax = plt.subplots(figsize=(9, 0.32 * len(bars) + 2.2))
    colour = colours({spp for _, _, spp in bars})
    labels = [label for label, _, _ in bars]
    ax.barh(range(len(bars)), [ratio for _, ratio, _ in bars], color=[colour[s] for _, _, s in bars])
    for i, (_, ratio, _) in enumerate(bars):
        ax.annotate(f"{ratio:.2g}×", (ratio, i), textcoords="offset points", xytext=(3, -3), fontsize=7)
    ax.set_yticks(range(len(bars)))
    ax.set_yticklabels(labels, fontsize=7)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.axvline(1, color="black", linewidth=1)
    ax.set_xlabel("gpu time / cpu time (below 1: the GPU path is faster)")
    ax.grid(True, axis="x", which="both", alpha=0.25)
    figure.suptitle(title(rows, "Peer ratio: the GPU path against the CPU reference"), fontsize=9)
    figure.tight_layout()
    save(figure, out, "peer_ratio")


def cell(value, format="{:.3g}"):
    if value is None:
        return ""
    if isinstance(value, float) and math.isinf(value):
        return "∞"
    return format.format(value)


def percent(value):
    return "" if value is None else f"{100 * value:.3f}"


def tables(rows):
    lines = [f"Measured {rows[0]['date']} at commit `{rows[0]['commit']}` (plan `{rows[0]['plan']}`) on "
             f"{rows[0]['host_cpu']}, {int(rows[0]['host_threads'])} threads. Errors against "
             f"`{rows[0]['reference_method']}` on the cpu; the converged image has "
             f"{cell(next((r['reference_spp'] for r in rows if r['reference_spp']), None), '{:.0f}')} spp.", ""]
    cpu = {(r["group"], r["scene"], r["method"], r["accel"], r["spp"], r["threshold"]): r["median_ms"]
           for r in rows if r["peer"] == "cpu"}

    def versus_cpu(r):
        if r["method"] == "own":  # another ray tracer: against the CPU backend's default
            base = cpu.get((r["group"], r["scene"], "auto", "auto", "1", None))
        else:
            base = cpu.get((r["group"], r["scene"], r["method"], r["accel"], r["spp"], r["threshold"]))
        return "" if base is None or r["peer"] == "cpu" else f"{r['median_ms'] / base:.2f}"

    lines += ["### Speed against accuracy", "",
              "| scene | peer | method | spp | ms (median) | min–max | runs | rays/px | × cpu | bad % | max step | PSNR dB | numerical bad % |",
              "|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        if r["group"] in ("reference", "accuracy"):
            spp = "adaptive" if r["spp"] == "adaptive" else r["spp"]
            lines.append(f"| {r['scene']} | {r['peer']} | {r['method']} | {spp} | {r['median_ms']:.1f} | "
                         f"{r['min_ms']:.1f}–{r['max_ms']:.1f} | {int(r['runs'])} | {r['rays_per_pixel']:.2f} | "
                         f"{versus_cpu(r)} | {percent(r['bad_fraction'])} | {cell(r['max_step'], '{:.0f}')} | "
                         f"{cell(r['psnr_db'], '{:.1f}')} | {percent(r['num_bad_fraction'])} |")
    sweep = [r for r in rows if r["group"] == "threshold"]
    if sweep:
        lines += ["", "### Adaptive sampling's threshold (cpu)", "",
                  "| scene | method | threshold (steps) | ms | rays/px | refined % | bad % | max step | PSNR dB |",
                  "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
        for r in sweep:
            pixels = r["width"] * r["height"]
            lines.append(f"| {r['scene']} | {r['method']} | {r['threshold']:g} | {r['median_ms']:.1f} | "
                         f"{r['rays_per_pixel']:.2f} | {100 * r['refined_pixels'] / pixels:.2f} | "
                         f"{percent(r['bad_fraction'])} | {cell(r['max_step'], '{:.0f}')} | {cell(r['psnr_db'], '{:.1f}')} |")
    for group, heading in (("spheres", "Time against sphere count"), ("pixels", "Time against image size")):
        here = [r for r in rows if r["group"] == group]
        if not here:
            continue
        lines += ["", f"### {heading} (1 spp)", "", "| scene | peer | method | accel | ms (median) | × cpu | M rays/s |",
                  "|---|---|---|---|---:|---:|---:|"]
        for r in here:
            lines.append(f"| {r['scene']} | {r['peer']} | {r['method']} | {r['accel']} | {r['median_ms']:.1f} | "
                         f"{versus_cpu(r)} | {r['primary_rays'] / r['median_ms'] / 1e3:.1f} |")
    lines += peer_table(rows)
    seen = set()
    lines += ["", "### One-off costs", "", "| peer | method | setup ms | pipeline ms | first dispatch ms |",
              "|---|---|---:|---:|---:|"]
    for r in rows:
        key = (r["peer"], r["method"])  # the one-off costs do not depend on the scene
        if key not in seen:
            seen.add(key)
            lines.append(f"| {r['peer']} | {r['method']} | {r['setup_ms']:.1f} | {r['pipeline_ms']:.1f} | "
                         f"{r['first_dispatch_ms']:.1f} |")
    return "\n".join(lines) + "\n"


def peer_table(rows):
    """The peers at 64, 512 and 4096 spheres: time, speed-ups, and the rates against the
    machine's ceiling. A case's sphere-test rate is the tutorial's count for the scene (the
    brute-force work) over the case's time: with a BVH it can pass the ceiling, which is the
    point of a BVH."""
    here = [r for r in rows if r["group"] == "spheres" and int(r["spheres"]) in PEER_TABLE_SPHERES
            and (r["method"] == "own" or (r["accel"] == "auto" and r["method"] in ("auto", "seed")))]
    if not here:
        return []
    by_scene = defaultdict(dict)
    for r in here:
        by_scene[r["scene"]][series_name(r)] = r
    ceiling = rows[0]["fma_per_s"] / OPERATIONS_PER_TEST
    lines = ["", "### Peers (1 spp, 640×480 unless the scene says otherwise)", "",
             f"Ceiling: {rows[0]['fma_per_s'] / 1e9:.1f} G FMA/s on {int(rows[0]['host_threads'])} threads, "
             f"so at most {ceiling / 1e9:.2f} G sphere tests/s at {OPERATIONS_PER_TEST} operations a test.", "",
             "| scene | peer | ms (median) | BVH build ms (apart) | × faster than tutorial | ÷ embree | M rays/s | G sphere tests/s (brute-force work ÷ time) | % of ceiling |",
             "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for scene, series in by_scene.items():
        tutorial, embree = series.get("tutorial"), series.get("embree")
        tests = tutorial["sphere_tests"] if tutorial else None
        for name in sorted(series, key=lambda n: series[n]["median_ms"]):
            r = series[name]
            speedup = f"{tutorial['median_ms'] / r['median_ms']:.1f}" if tutorial else ""
            versus_embree = f"{r['median_ms'] / embree['median_ms']:.2f}" if embree else ""
            rate = tests / (r["median_ms"] / 1e3) if tests else None
            lines.append(f"| {scene} | {name} | {r['median_ms']:.1f} | {cell(r.get('build_ms'))} | {speedup} | {versus_embree} | "
                         f"{r['primary_rays'] / r['median_ms'] / 1e3:.1f} | {cell(rate and rate / 1e9)} | "
                         f"{cell(rate and 100 * rate / ceiling, '{:.0f}')} |")
    return lines


BLOCKS = ("tables", "targets")


def markers(block):
    return f"<!-- {block}:begin -->", f"<!-- {block}:end -->"


def replace_tables(path, texts):
    """Puts each block's text between its markers; a block whose markers the file lacks is left
    out, and a file with none of them is bad input."""
    try:
        with open(path) as f:
            document = f.read()
    except OSError as error:
        raise InputError(f"{path}: {error.strerror}")
    updated, replaced = document, 0
    for block, text in texts.items():
        begin, end = markers(block)
        start, stop = updated.find(begin), updated.find(end)
        if start < 0 or stop < start:
            continue
        updated = updated[:start + len(begin)] + "\n" + text + updated[stop:]
        replaced += 1
    if not replaced:
        wanted = " or ".join(" ... ".join(markers(block)) for block in texts)
        raise InputError(f"{path}: no {wanted} markers to put the tables between")
    temporary = path + ".tmp"
    with open(temporary, "w") as f:
        f.write(updated)
    os.replace(temporary, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results", nargs="+", help="results.csv from raytrace-bench; several: side by side")
    parser.add_argument("--out", required=True, help="folder for the charts and tables.md")
    parser.add_argument("--markdown", help="a Markdown file whose tables sections to replace")
    parser.add_argument("--blocks", default=",".join(BLOCKS),
                        help="which marked sections --markdown replaces: tables (the plan's tables), "
                             "targets (issues 12 and 13's targets and auto's table)")
    args = parser.parse_args()
    try:
        blocks = args.blocks.split(",")
        unknown = [b for b in blocks if b not in BLOCKS]
        if unknown:
            raise InputError(f"--blocks: unknown section '{unknown[0]}' (known: {', '.join(BLOCKS)})")
        runs = [read_results(path) for path in args.results]
        rows = merge(runs)
        os.makedirs(args.out, exist_ok=True)
        speed_accuracy(rows, args.out)
        scaling(rows, args.out)
        peer_ratio(rows, args.out)
        texts = {"tables": tables(rows), "targets": plot_targets.tables(runs, rows)}
        if args.markdown:
            replace_tables(args.markdown, {b: texts[b] for b in blocks})
        else:
            with open(os.path.join(args.out, "tables.md"), "w") as f:
                f.write(texts["tables"] + "\n" + texts["targets"])
    except InputError as error:
        print(f"plot.py: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
