#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""bezmesh killed (SIGKILL) at random instants of a run with a frame every step, then
continued with --restart DIR, until the run is done; after every kill the folder must
hold only whole files that agree, and the finished folder must be the uninterrupted run's,
byte for byte. Standard library only.

After a kill, the folder's files must be those of the uninterrupted run (REF) at one of its
commits (Apps/Outputs/RunOutputs.h):
- settings.txt equal to REF's;
- every frame on disk equal to REF's frame of that name (a frame written in place and cut
  short by the kill fails here);
- bezmesh.pvd equal to REF's with its entries cut after the k-th (k >= 1), each of its
  frames on disk;
- stats.csv equal to REF's cut after the row of the last listed frame, or of the next
  frame when that frame is on disk (killed between the last two renames of a commit);
- nothing else but partial files (".NAME.partial") of those names.
The restart must say it continues from the last listed frame. Kills land at uniform random
delays after the run's first frame (a restart: after its start) over the uninterrupted
run's duration; a run that finishes before its kill is not counted, and the delays shrink
until kills land inside runs, so no instant of the machine's speed is assumed. Chains of
kills (a restart killed again) are part of the count.

Usage: kill_and_restart.py BEZMESH WORKDIR [KILLS] [SEED]
"""

import filecmp
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import time

RUN = ["--shape", "cell", "--copies", "12", "--rows", "4", "--spacing", "10,5.5",
       "--shape-centre=-54,-8.25", "--flow", "cylinder", "--radius", "6",
       "--end-time", "1.2", "--dt", "0.1", "--every", "1", "--coarsen-every", "4"]
STEPS = 12
NAME = re.compile(r"^(settings\.txt|bezmesh\.pvd|stats\.csv|frame_[0-9]{6}\.vtu)$")


class Failed(Exception):
    pass


def run_to_end(command, stderr_file=None):
    result = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        raise Failed("%s exited with %d: %s" % (" ".join(command), result.returncode, result.stderr))
    return result.stderr


def lines(path):
    with open(path) as f:
        return f.read().splitlines(keepends=True)


class Reference:
    def __init__(self, folder):
        self.folder = folder
        self.pvd = lines(os.path.join(folder, "bezmesh.pvd"))
        self.entries = [l for l in self.pvd if "<DataSet " in l]
        self.head = self.pvd[:3]
        self.tail = self.pvd[3 + len(self.entries):]
        self.stats = lines(os.path.join(folder, "stats.csv"))
        if len(self.entries) != STEPS + 1 or len(self.stats) != STEPS + 2:
            raise Failed("the uninterrupted run has %d frames and %d table lines, expected %d and %d"
                         % (len(self.entries), len(self.stats), STEPS + 1, STEPS + 2))

    def same(self, folder, name):
        return filecmp.cmp(os.path.join(folder, name), os.path.join(self.folder, name), shallow=False)


def step_of(entry):
    return int(re.search(r'file="frame_([0-9]{6})\.vtu"', entry).group(1))


def check_after_kill(folder, ref):
    """The folder is REF at one of its commits; returns (last listed step, partial files)."""
    names = os.listdir(folder)
    partial = [n for n in names if n.startswith(".") and n.endswith(".partial")]
    for name in names:
        if name in partial:
            name = name[1:-len(".partial")]
        if not NAME.match(name):
            raise Failed("unexpected file %s in %s" % (name, folder))
    frames = sorted(n for n in names if n.startswith("frame_"))
    for name in frames + ["settings.txt"]:
        if not ref.same(folder, name):
            raise Failed("%s differs from the uninterrupted run's (cut short?)" % name)
    pvd = lines(os.path.join(folder, "bezmesh.pvd"))
    k = len(pvd) - len(ref.head) - len(ref.tail)
    if k < 1 or pvd != ref.head + ref.entries[:k] + ref.tail:
        raise Failed("bezmesh.pvd is not the uninterrupted run's cut after an entry:\n" + "".join(pvd))
    listed = step_of(ref.entries[k - 1])
    missing = [step_of(e) for e in ref.entries[:k] if "frame_%06d.vtu" % step_of(e) not in frames]
    if missing:
        raise Failed("bezmesh.pvd lists frames that are not on disk: %s" % missing)
    stats = lines(os.path.join(folder, "stats.csv"))
    last = len(stats) - 2  # the step of the last row (rows are steps 0, 1, ...)
    committing = last == listed + 1 and ("frame_%06d.vtu" % last) in frames
    if stats != ref.stats[:len(stats)] or not (last == listed or committing):
        raise Failed("stats.csv (last row: step %d) does not agree with bezmesh.pvd (last frame: "
                     "step %d)" % (last, listed))
    return listed, len(partial)


def main():
    program, work = sys.argv[1], sys.argv[2]
    kills = int(sys.argv[3]) if len(sys.argv) > 3 else 20
    rng = random.Random(int(sys.argv[4]) if len(sys.argv) > 4 else 2026)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    ref_folder = os.path.join(work, "uninterrupted")
    begun = time.monotonic()
    run_to_end([program] + RUN + ["--output", ref_folder])
    duration = time.monotonic() - begun
    ref = Reference(ref_folder)
    print("uninterrupted run: %d frames in %.2f s" % (STEPS + 1, duration))

    folder = os.path.join(work, "killed")
    counted, attempts, mid_write, chains = 0, 0, 0, 0
    delay = duration
    while counted < kills:
        attempts += 1
        if attempts > 20 * kills:
            raise Failed("only %d of %d kills landed inside a run" % (counted, kills))
        shutil.rmtree(folder, ignore_errors=True)
        command = [program] + RUN + ["--output", folder]
        restarted = False
        while True:
            process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            if not restarted:  # after the first frame: a folder the restart can continue
                while not os.path.exists(os.path.join(folder, "bezmesh.pvd")) and process.poll() is None:
                    time.sleep(0.002)
            time.sleep(rng.uniform(0.0, delay))
            if process.poll() is None:
                process.send_signal(signal.SIGKILL)
            _, err = process.communicate()
            if process.returncode not in (0, -signal.SIGKILL):
                raise Failed("%s exited with %d: %s" % (" ".join(command), process.returncode, err))
            if process.returncode == 0:
                delay *= 0.7  # finished before the kill: aim earlier
                break
            counted += 1
            listed, partial = check_after_kill(folder, ref)
            mid_write += partial > 0
            print("kill %2d: %s at frame %d%s" % (counted, "restart" if restarted else "run",
                                                   listed, ", a partial file left" if partial else ""))
            command = [program, "--restart", folder]
            if counted == kills or rng.random() < 0.5:
                err = run_to_end(command)
                wanted = "continuing from '%s/frame_%06d.vtu'" % (folder, listed)
                if wanted not in err:
                    raise Failed("the restart did not continue from the last listed frame %d: %s"
                                 % (listed, err))
                break
            restarted = True
            chains += 1
        mismatched = sorted(set(os.listdir(folder)) ^ set(os.listdir(ref_folder)))
        mismatched += [n for n in os.listdir(folder) if n not in mismatched and not ref.same(folder, n)]
        if mismatched:
            raise Failed("the continued run differs from the uninterrupted one: %s" % mismatched)
    print("%d kills (%d of a restart, %d while a file was being written) in %d runs: every "
          "folder whole and consistent, every continuation identical to the uninterrupted run"
          % (counted, chains, mid_write, attempts))


if __name__ == "__main__":
    try:
        main()
    except Failed as failure:
        print("FAILED: %s" % failure)
        sys.exit(1)
