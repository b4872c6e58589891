#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Benchmarks/print_table.py on hand-made results: the targets it prints are computed from
the counters as documented (the thread target from BM_ThreadSpeedup, medians of the
repetitions, flatness from the largest size over the smallest, the formula flow over the
built-in one), a file cut short is salvaged, and the exit status does not depend on the
targets. Standard library only.

Usage: test_print_table.py PATH/TO/print_table.py
"""

import json
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

PRINT_TABLE = None  # set from the command line


def iteration(name, repetition=0, repetitions=1, **counters):
    entry = {"name": name, "run_name": name, "run_type": "iteration", "repetitions": repetitions,
             "repetition_index": repetition, "threads": 1, "iterations": 1, "real_time": 1.0,
             "cpu_time": 1.0, "time_unit": "ms"}
    entry.update(counters)
    return entry


def thread_rounds():
    """Three repetitions of BM_ThreadSpeedup at 1e3 (medians: 1.7, 1.9, 0.89, 1.0, 1.3) and
    one at 1e4 that meets the target."""
    name = "BM_ThreadSpeedup/triangles:1000/iterations:5/real_time"
    values = [(1.5, 1.8, 0.83, 1.0, 1.2), (1.9, 2.0, 0.95, 1.1, 1.3), (1.7, 1.9, 0.89, 0.9, 1.4)]
    entries = [iteration(name, k, 3, two_threads_speedup=t, two_copies_speedup=c,
                         share_of_machine=s, alone_faster_ms=f, alone_slower_ms=w)
               for k, (t, c, s, f, w) in enumerate(values)]
    entries.append(iteration("BM_ThreadSpeedup/triangles:10000/iterations:5/real_time",
                             two_threads_speedup=1.85, two_copies_speedup=1.9,
                             share_of_machine=0.97, alone_faster_ms=10.0, alone_slower_ms=10.5))
    return entries


def step_runs():
    """Cells on 1 thread at 1e3 and 1e6: flatness 1.2 / 1.0."""
    return [iteration("BM_StepCells/triangles:1000/threads:1/iterations:20/real_time",
                      ms_per_1000_triangles=1.0, bytes_per_triangle=250.0, threads=1),
            iteration("BM_StepCells/triangles:1000000/threads:1/iterations:3/real_time",
                      ms_per_1000_triangles=1.2, bytes_per_triangle=310.0, threads=1)]


def vortex_runs():
    """Three repetitions of each flow of BM_StepVortex (medians: built-in 2.0, formula 3.0;
    in CPU time 1.6 and 2.0)."""
    entries = []
    for flow, costs, cpu in (("builtin", (2.1, 2.0, 1.9), (1.6, 1.5, 1.7)),
                             ("formula", (3.3, 2.9, 3.0), (2.0, 2.1, 1.9))):
        name = f"BM_StepVortex/{flow}/iterations:800/real_time"
        entries += [iteration(name, k, 3, ms_per_1000_triangles=cost, cpu_ms_per_1000_triangles=c,
                              triangles=5000.0)
                    for k, (cost, c) in enumerate(zip(costs, cpu))]
    return entries


def run_table(folder):
    return subprocess.run([sys.executable, str(PRINT_TABLE), str(folder)], capture_output=True,
                          text=True, check=False)


def target_line(output, target, where):
    for line in output.splitlines():
        if line.startswith(target) and where in line:
            return " ".join(line.split())
    raise AssertionError(f"no {target} line for {where} in:\n{output}")


class PrintTableTargets(unittest.TestCase):
    def setUp(self):
        self.folder = tempfile.TemporaryDirectory()
        self.path = Path(self.folder.name)

    def tearDown(self):
        self.folder.cleanup()

    def write(self, program, entries):
        text = json.dumps({"context": {"date": "2026-12-18T00:00:00"}, "benchmarks": entries})
        (self.path / f"{program}.json").write_text(text, encoding="utf-8")

    def test_thread_target_is_the_median_of_the_paired_rounds(self):
        self.write("BenchmarkStep", step_runs() + thread_rounds())
        result = run_table(self.path)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(
            target_line(result.stdout, "thread_speedup", "triangles:1000 "),
            "thread_speedup BM_ThreadSpeedup/triangles:1000 1.7 >= 1.8 "
            "MISSED (machine: 1.9, 89% of it; vCPUs 1.30x apart)")
        self.assertEqual(
            target_line(result.stdout, "thread_speedup", "triangles:10000"),
            "thread_speedup BM_ThreadSpeedup/triangles:10000 1.85 >= 1.8 "
            "met (machine: 1.9, 97% of it; vCPUs 1.05x apart)")

    def test_flatness_and_bytes(self):
        self.write("BenchmarkStep", step_runs())
        result = run_table(self.path)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(target_line(result.stdout, "cost_flatness", "BM_StepCells"),
                         "cost_flatness BM_StepCells threads:1, 1000000 vs 1000 1.2 <= 1.5 met")
        self.assertIn("bytes_per_triangle BM_StepCells/triangles:1000000/threads:1 310 <= 300 MISSED",
                      " ".join(result.stdout.split()))
        self.assertIn("thread_speedup not measured >= 1.8", " ".join(result.stdout.split()))

    def test_formula_over_builtin_is_the_ratio_of_the_medians(self):
        self.write("BenchmarkStep", step_runs() + vortex_runs())
        result = run_table(self.path)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(target_line(result.stdout, "formula_over_builtin", "BM_StepVortex"),
                         "formula_over_builtin BM_StepVortex threads:1, formula / builtin 1.5 "
                         "<= 1.3 MISSED (CPU time: 1.25)")
        # Named by their flow, not by a size: no flatness is made of them.
        self.assertNotIn("cost_flatness BM_StepVortex", " ".join(result.stdout.split()))

    def test_a_file_cut_short_is_salvaged(self):
        text = json.dumps({"context": {}, "benchmarks": step_runs()})
        cut = text[: text.rindex("{")]  # the last entry lost, as when a program is killed
        (self.path / "BenchmarkStep.json").write_text(cut, encoding="utf-8")
        result = run_table(self.path)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("is cut short", result.stderr)
        self.assertIn("its 1 complete entries are shown", result.stderr)
        self.assertIn("BM_StepCells/triangles:1000/threads:1", result.stdout)

    def test_bad_arguments(self):
        self.assertEqual(run_table(self.path / "missing").returncode, 2)
        self.assertEqual(run_table(self.path).returncode, 1)  # no results in the folder


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        sys.exit(2)
    PRINT_TABLE = Path(sys.argv.pop(1))
    unittest.main()
