#!/usr/bin/env python3
"""readme_recipes.py README.md: the README's recipe block (the first ```sh block after
"## Using it"), one command a line (continuations joined), with what takes wall-clock time
made shorter for a test: a real-time run gets `--set duration_s=1`, `reproduce` `--quick`,
`bench` one short scenario; lockstep runs and sweeps run as written (seconds in all). Printed
one command a line, for readme_recipes_run_in_order.sh."""
import re
import sys

text = open(sys.argv[1]).read()
block = text[text.index("## Using it"):]
block = block[block.index("```sh\n") + len("```sh\n"):]
block = block[:block.index("```")]
lines, pending = [], ""
for raw in block.splitlines():
    if raw.rstrip().endswith("\\"):
        pending += raw.rstrip()[:-1] + " "
        continue
    lines.append(pending + raw.strip())
    pending = ""


def shorter(line):
    command, comment = (re.split(r"\s+#\s", line, maxsplit=1) + [""])[:2]
    words = command.split()
    if re.search(r"aerocosim (-q )?run ", command) and "--realtime" in command:
        command += " --set duration_s=1"
    elif " reproduce " in command:
        command += " --quick"
    elif re.search(r"aerocosim bench\b", command):
        command += " --scenario rc_tracking --duration 0.5"
    return command if words else ""


for line in lines:
    command = shorter(line)
    if command:
        print(command)
