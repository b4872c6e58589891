#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Prints the Google Benchmark JSON results of a folder as readable tables.

Usage: print_table.py RESULTS_DIR

One section per program (RESULTS_DIR/<program>.json, as scripts/run-benchmarks.sh writes
them): each benchmark's name, real time per iteration and every user counter it reported.
Then a "Targets" section compares the reserved counters with the issue's targets; they
are printed, never asserted (the exit status does not depend on them):

  speedup_vs_gmsh                     >= 30   counter, per benchmark
  cost_flatness                       <= 1.5  ms_per_1000_triangles at the largest size over
                                              the smallest, per family and thread count (and
                                              per other argument, e.g. Cells vs Domain)
  bytes_per_triangle                  <= 300  counter, per benchmark
  triangle_ratio_linear_over_curved   >= 5    counter, per benchmark (BenchmarkBoundaryError:
                                              the curved mesh at the loosest boundary turn
                                              bound; triangle_ratio_at_default_turn is
                                              printed with the other counters)
  thread_speedup                      >= 1.8  two_threads_speedup of BM_ThreadSpeedup, for
                                              many objects (the grid of cells): 2 threads
                                              over the faster vCPU alone, in the same
                                              rounds as what the machine gives two threads
                                              (two_copies_speedup: two independent 1-thread
                                              copies at once, one per vCPU), printed beside
                                              it with the share (share_of_machine) and
                                              how far apart the vCPUs ran alone
  formula_over_builtin                <= 1.3  ms_per_1000_triangles of the formula flow over
                                              the built-in one, the same flow on the same
                                              steps (BM_StepVortex/formula over
                                              BM_StepVortex/builtin, medians), and beside it
                                              the same of cpu_ms_per_1000_triangles

A benchmark name is "family/arg/arg...": the family is the part before the first '/'.
An argument "threads:N" (or "smp_threads:N": any key with "thread") gives the thread count,
else the JSON 'threads' field does (a user counter named 'threads' overrides that field).
A bare integer or "key:integer" is a size (a key with "triangle", "size", ... first), and
options of the library (min_time:..., real_time, ...) are ignored. Standard library only.
"""

import json
import math
import re
import shutil
import signal
import sys
from collections import defaultdict
from pathlib import Path

# Fields every Google Benchmark JSON entry has or may have; every other numeric field is a
# user counter. items_per_second and bytes_per_second are shown as counters.
STANDARD_FIELDS = {
    "name", "family_index", "per_family_instance_index", "run_name", "run_type",
    "repetitions", "repetition_index", "threads", "iterations", "real_time", "cpu_time",
    "time_unit", "label", "error_occurred", "error_message", "aggregate_name",
    "aggregate_unit", "big_o", "rms",
}
# Name parts that are settings of the run, not of the measured case.
RUN_OPTION = re.compile(
    r"^(min_time|min_warmup_time|repeats|iterations):|^(real_time|manual_time|process_time)$")
# "threads:N" (the library's ->Threads(N)) or any other "...thread...:N" argument.
THREADS_PART = re.compile(r"^\w*threads?\w*:(\d+)$", re.IGNORECASE)
SIZE_PART = re.compile(r"^(?:([A-Za-z_][\w.]*):)?(\d+)$")
SECONDS_PER_UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}

COST_COUNTER = "ms_per_1000_triangles"
# Tables wider than this are split into blocks of columns (the terminal's width if known).
LINE_WIDTH = max(100, shutil.get_terminal_size((160, 24)).columns)


# --- Reading ---------------------------------------------------------------------------

def salvage(text):
    """(context, entries) of a file cut short (a program that crashed or was killed):
    Google Benchmark writes one entry at a time, so the complete ones can be kept."""
    decoder = json.JSONDecoder()
    context = {}
    found = re.search(r'"context"\s*:\s*', text)
    if found:
        try:
            context = decoder.raw_decode(text, found.end())[0]
        except ValueError:
            pass
    entries = []
    found = re.search(r'"benchmarks"\s*:\s*\[\s*', text)
    position = found.end() if found else len(text)
    while position < len(text):
        try:
            entry, position = decoder.raw_decode(text, position)
        except ValueError:
            break
        entries.append(entry)
        position = re.compile(r"\s*,?\s*").match(text, position).end()
    return context, entries


def warn(message):
    sys.stdout.flush()  # keep the order of the tables and the warnings
    print(f"warning: {message}", file=sys.stderr)


def load_results(folder):
    """{program: (context, [benchmark entries])} from folder/*.json, in name order."""
    programs = {}
    for path in sorted(Path(folder).glob("*.json")):
        try:
            text = path.read_text(encoding="utf-8")
        except OSError as error:
            warn(f"{path} skipped: {error}")
            continue
        try:
            data = json.loads(text)
            programs[path.stem] = (data.get("context", {}), data.get("benchmarks", []))
        except ValueError as error:
            context, entries = salvage(text)
            warn(f"{path} is cut short ({error}); its {len(entries)} complete entries are shown")
            programs[path.stem] = (context, entries)
    return programs


def counters_of(entry):
    return {key: value for key, value in entry.items()
            if key not in STANDARD_FIELDS and isinstance(value, (int, float))
            and not isinstance(value, bool)}


# --- Formatting ------------------------------------------------------------------------

def format_time(value, unit):
    seconds = value * SECONDS_PER_UNIT.get(unit, 1e-9)
    for name, scale in (("ns", 1e-9), ("us", 1e-6), ("ms", 1e-3)):
        if seconds < 1000 * scale:
            return f"{seconds / scale:.3g} {name}"
    return f"{seconds:.3g} s"


def format_number(value):
    if value == 0 or not math.isfinite(value):
        return f"{value:g}"
    magnitude = abs(value)
    for suffix, scale in (("G", 1e9), ("M", 1e6), ("k", 1e3)):
        if magnitude >= scale:
            return f"{value / scale:.4g}{suffix}"
    return f"{value:.4g}"


def display_name(name):
    """The name without run options (min_time:..., real_time): they are not the case."""
    return "/".join(part for part in name.split("/") if not RUN_OPTION.match(part))


def print_rows(rows, text_columns=1):
    """Rows of cells (the first is the header); the first text_columns are left-aligned,
    the numbers after them right-aligned."""
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    for index, row in enumerate(rows):
        cells = [cell.ljust(w) if i < text_columns else cell.rjust(w)
                 for i, (cell, w) in enumerate(zip(row, widths))]
        print("  ".join(cells).rstrip())
        if index == 0:
            print("  ".join("-" * w for w in widths))


def print_wrapped(rows, line_width):
    """print_rows, with the columns after the first split into blocks that fit line_width;
    every block repeats the first (name) column."""
    column_width = [max(len(row[i]) for row in rows) + 2 for i in range(len(rows[0]))]
    blocks, current, used = [], [], column_width[0]
    for i in range(1, len(rows[0])):
        if current and used + column_width[i] > line_width:
            blocks.append(current)
            current, used = [], column_width[0]
        current.append(i)
        used += column_width[i]
    blocks.append(current)
    for number, block in enumerate(blocks):
        if number > 0:
            print()
        print_rows([[row[0]] + [row[i] for i in block] for row in rows])


def context_line(program, context):
    parts = [context.get("date", "")[:10]]
    if "num_cpus" in context:
        parts.append(f"{context['num_cpus']} CPUs at {context.get('mhz_per_cpu', '?')} MHz")
    if context.get("load_avg"):
        parts.append(f"load {context['load_avg'][0]:.2f}")
    if context.get("bezmesh_quick") == "1":
        parts.append("quick")
    parts = [part for part in parts if part]
    return f"{program} ({', '.join(parts)})" if parts else program


def shown_entries(entries):
    """A repeated benchmark (repetitions > 1) is shown by its median aggregate, the others
    by their one run; in their order of registration (interleaved repetitions end up in
    the file in a random order)."""
    shown = []
    for entry in entries:
        repeated = entry.get("repetitions", 1) > 1
        if entry.get("run_type", "iteration") == "aggregate":
            if entry.get("aggregate_name") == "median":
                shown.append(entry)
        elif not repeated or entry.get("error_occurred"):
            shown.append(entry)
    return sorted(shown, key=lambda e: (e.get("family_index", 0),
                                        e.get("per_family_instance_index", 0)))


def median(values):
    ordered = sorted(values)
    middle = len(ordered) // 2
    return ordered[middle] if len(ordered) % 2 else 0.5 * (ordered[middle - 1] + ordered[middle])


def print_program(program, context, entries):
    print(context_line(program, context))
    if not entries:
        print("  (no benchmark ran)\n")
        return
    columns = []
    # Runs told apart only by their thread count (a 'threads' counter) need it shown.
    if any(entry.get("threads", 1) != 1 for entry in entries):
        columns.append("threads")
    for entry in entries:
        columns += [key for key in counters_of(entry) if key not in columns]
    rows = [["benchmark", "time"] + columns]
    for entry in shown_entries(entries):
        if entry.get("error_occurred"):
            rows.append([display_name(entry["name"]), "error: " + entry.get("error_message", "")]
                        + [""] * len(columns))
            continue
        counters = counters_of(entry)
        counters["threads"] = entry.get("threads", 1)
        rows.append([display_name(entry["name"]),
                     format_time(entry.get("real_time", 0.0), entry.get("time_unit", "ns"))]
                    + [format_number(counters[c]) if c in counters else "" for c in columns])
    print_wrapped(rows, LINE_WIDTH)
    print()


# --- Benchmark names -------------------------------------------------------------------

class Case:
    """A benchmark name taken apart: family, size, thread count and the other arguments."""

    def __init__(self, entry):
        parts = entry["name"].split("/")
        self.family = parts[0]
        self.threads = None
        self.size = None
        self.variant = []
        sizes = []
        for part in parts[1:]:
            threads = THREADS_PART.match(part)
            if threads:
                self.threads = int(threads.group(1))
            elif not RUN_OPTION.match(part):
                size = SIZE_PART.match(part)
                if size:
                    sizes.append((size.group(1) or "", int(size.group(2)), part))
                else:
                    self.variant.append(part)
        if self.threads is None and isinstance(entry.get("threads"), (int, float)):
            self.threads = int(entry["threads"])
        if sizes:
            chosen = self._size_argument(sizes)
            self.size = chosen[1]
            self.variant += [s[2] for s in sizes if s is not chosen]

    @staticmethod
    def _size_argument(sizes):
        """The argument that names a size ("triangles:1000"), else the first integer."""
        for size in sizes:
            if re.search(r"triangle|size|cells|count|objects|^n$", size[0], re.IGNORECASE):
                return size
        return sizes[0]

    def group(self):
        """Family (and other arguments, when a family has several cases), threads."""
        label = "/".join([self.family] + self.variant)
        return f"{label} threads:{self.threads if self.threads is not None else 1}"


def measured_entries(programs):
    """Successful per-iteration entries (no aggregates) of every program, with their cases;
    repetitions (same name and thread count) are merged by their median, counter by
    counter (a slow spell of the machine then moves it less than a mean)."""
    by_run = defaultdict(list)
    for _, entries in programs.values():
        for entry in entries:
            if entry.get("run_type", "iteration") == "iteration" and not entry.get("error_occurred"):
                by_run[(entry["name"], entry.get("threads"))].append(entry)
    merged = []
    for (name, _), runs in by_run.items():
        counters = defaultdict(list)
        for run in runs:
            for key, value in counters_of(run).items():
                counters[key].append(value)
        merged.append((name, Case(runs[0]),
                       {key: median(values) for key, values in counters.items()}))
    return merged


# --- Targets ---------------------------------------------------------------------------

def counter_targets(entries, counter):
    """(benchmark, value) for every benchmark that reported the counter."""
    return [(display_name(name), counters[counter]) for name, _, counters in entries
            if counter in counters]


def cost_flatness(entries):
    """(group, ratio) of ms_per_1000_triangles at the largest size over the smallest."""
    groups = defaultdict(dict)
    for _, case, counters in entries:
        if COST_COUNTER in counters and case.size is not None:
            groups[case.group()][case.size] = counters[COST_COUNTER]
    results = []
    for group, by_size in sorted(groups.items()):
        if len(by_size) >= 2 and by_size[min(by_size)] > 0:
            smallest, largest = min(by_size), max(by_size)
            results.append((f"{group}, {largest} vs {smallest}",
                            by_size[largest] / by_size[smallest]))
    return results


# The thread target is for many objects (vtkSMPTools across objects): BM_ThreadSpeedup
# steps the grid of cells. The 1- and 2-thread runs of BM_StepCells are minutes apart in
# the interleaved repetitions, and the machine drifts between them (1.31 to 1.86 in one
# run): their ratio is not the target's measure.
THREAD_COUNTER = "two_threads_speedup"
MACHINE_COUNTER = "two_copies_speedup"
SHARE_COUNTER = "share_of_machine"
FASTER_COUNTER = "alone_faster_ms"  # one step alone on each vCPU: how unequal they ran
SLOWER_COUNTER = "alone_slower_ms"


def thread_speedup(entries):
    """(case, ratio, note) of BM_ThreadSpeedup's two_threads_speedup by size; the note
    gives what the machine gave two copies in the same rounds, and the share."""
    results = []
    for name, case, counters in sorted(entries, key=lambda e: (e[1].family, e[1].size or 0)):
        if THREAD_COUNTER not in counters:
            continue
        note = ""
        if MACHINE_COUNTER in counters and SHARE_COUNTER in counters:
            note = (f" (machine: {format_number(counters[MACHINE_COUNTER])}, "
                    f"{100 * counters[SHARE_COUNTER]:.0f}% of it")
            if counters.get(FASTER_COUNTER, 0) > 0 and SLOWER_COUNTER in counters:
                note += f"; vCPUs {counters[SLOWER_COUNTER] / counters[FASTER_COUNTER]:.2f}x apart"
            note += ")"
        results.append((display_name(name), counters[THREAD_COUNTER], note))
    return results


# A flow given as formulas against the same flow built in, on the same steps: the cost of
# evaluating the expressions. Benchmarks named "<family>/formula" and "<family>/builtin".
FORMULA_FLOW = "formula"
BUILTIN_FLOW = "builtin"


CPU_COST_COUNTER = "cpu_ms_per_1000_triangles"  # the same in the thread's CPU time


def formula_over_builtin(entries):
    """(case, ratio, note) of ms_per_1000_triangles, formula over built-in, per family and
    thread count; the note gives the ratio in CPU time when both report it."""
    costs = defaultdict(dict)
    for _, case, counters in entries:
        if COST_COUNTER in counters and case.variant and case.variant[-1] in (FORMULA_FLOW, BUILTIN_FLOW):
            label = "/".join([case.family] + case.variant[:-1])
            group = f"{label} threads:{case.threads if case.threads is not None else 1}"
            costs[group][case.variant[-1]] = counters
    results = []
    for group, by_flow in sorted(costs.items()):
        formula, builtin = by_flow.get(FORMULA_FLOW), by_flow.get(BUILTIN_FLOW)
        if not formula or not builtin or builtin[COST_COUNTER] <= 0:
            continue
        note = ""
        if formula.get(CPU_COST_COUNTER, 0) > 0 and builtin.get(CPU_COST_COUNTER, 0) > 0:
            note = f" (CPU time: {format_number(formula[CPU_COST_COUNTER] / builtin[CPU_COST_COUNTER])})"
        results.append((f"{group}, {FORMULA_FLOW} / {BUILTIN_FLOW}",
                        formula[COST_COUNTER] / builtin[COST_COUNTER], note))
    return results


TARGETS = [
    # name, how it is measured, comparison, target
    ("speedup_vs_gmsh", lambda e: counter_targets(e, "speedup_vs_gmsh"), ">=", 30.0),
    ("cost_flatness", cost_flatness, "<=", 1.5),
    ("bytes_per_triangle", lambda e: counter_targets(e, "bytes_per_triangle"), "<=", 300.0),
    ("triangle_ratio_linear_over_curved",
     lambda e: counter_targets(e, "triangle_ratio_linear_over_curved"), ">=", 5.0),
    ("thread_speedup", thread_speedup, ">=", 1.8),
    ("formula_over_builtin", formula_over_builtin, "<=", 1.3),
]


def print_targets(programs):
    print("Targets (printed, not asserted)")
    entries = measured_entries(programs)
    rows = [["target", "where", "measured", "target", "result"]]
    for name, measure, comparison, target in TARGETS:
        results = measure(entries)
        if not results:
            rows.append([name, "", "not measured", f"{comparison} {target:g}", ""])
        for where, value, *note in results:
            met = value >= target if comparison == ">=" else value <= target
            result = ("met" if met else "MISSED") + "".join(note)
            rows.append([name, where, format_number(value), f"{comparison} {target:g}", result])
    print_rows(rows, text_columns=2)
    if any(MACHINE_COUNTER in counters for _, _, counters in entries):
        print("\nthread_speedup: one simulation of the cells on 2 threads against the faster "
              "vCPU alone; machine: two independent copies of the 1-thread step, one per vCPU, "
              "against the same, in the same rounds (BM_ThreadSpeedup): the most 2 threads can "
              "give over 1 on this machine, whatever the code.")


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    if not Path(argv[1]).is_dir():
        print(f"print_table.py: {argv[1]} is not a folder", file=sys.stderr)
        return 2
    programs = load_results(argv[1])
    if not programs:
        print(f"print_table.py: no readable JSON results in {argv[1]}", file=sys.stderr)
        return 1
    for program, (context, entries) in programs.items():
        print_program(program, context, entries)
    print_targets(programs)
    return 0


if __name__ == "__main__":
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # quiet when piped into head
    sys.exit(main(sys.argv))
