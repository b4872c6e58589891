#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The README's C++ and Python pipelines are the installed example's code: every fenced
block of the README from the line that starts with "A C++ pipeline" to the next heading
appears, line by line (leading and trailing blanks aside, empty lines included), in the
example folder: a cpp block in one of its .cxx files, a cmake block in its
CMakeLists.txt, a python block in one of its .py files. Standard library only.

Usage: check_readme_example.py README.md EXAMPLE_FOLDER
"""

import sys
from pathlib import Path

SOURCES = {"cpp": "*.cxx", "cmake": "CMakeLists.txt", "python": "*.py"}


def pipeline_blocks(readme):
    """(language, [lines]) of the fenced blocks of the pipeline's part of the README."""
    blocks, inside, language, lines = [], False, None, []
    started = False
    for line in readme.splitlines():
        if not started:
            started = line.startswith("A C++ pipeline")
            continue
        if not inside and line.startswith("#"):
            break
        if line.startswith("```"):
            if inside:
                blocks.append((language, lines))
                inside, lines = False, []
            else:
                inside, language = True, line[3:].strip()
        elif inside:
            lines.append(line.strip())
    return blocks


def contains(text, block):
    """Whether the lines of block appear consecutively among the lines of text."""
    lines = [line.strip() for line in text.splitlines()]
    return any(lines[i:i + len(block)] == block for i in range(len(lines) - len(block) + 1))


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    readme, folder = Path(argv[1]), Path(argv[2])
    blocks = pipeline_blocks(readme.read_text(encoding="utf-8"))
    if not blocks:
        print(f"{readme}: no code block after 'A C++ pipeline'", file=sys.stderr)
        return 1
    failed = False
    for language, block in blocks:
        pattern = SOURCES.get(language)
        sources = sorted(folder.glob(pattern)) if pattern else []
        if not any(contains(path.read_text(encoding="utf-8"), block) for path in sources):
            print(f"{readme}: this {language or 'unlabelled'} block is in no {pattern or 'source'} "
                  f"of {folder}:\n  " + "\n  ".join(block), file=sys.stderr)
            failed = True
    if not failed:
        print(f"{len(blocks)} blocks of the README's pipeline match {folder}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
