#!/usr/bin/env python3
"""Checks a benchmark log against the EBNF of OMPL's logfile format.

Grammar: OMPL documentation "How to Benchmark Planners", section "The benchmark logfile format"
(https://ompl.kavrakilab.org/benchmark.html; doc/markdown/benchmark.md in ompl/ompl). The log is
read in the order of OMPL's scripts/ompl_benchmark_statistics.py readBenchmarkLog (OMPL 1.5/1.6):
an optional part is recognised by the words of its line, as that script does, and every count
line must agree with the lines that follow it. Besides the grammar it checks what the script and
Planner Arena rely on, the same rules as graspkit's writer (docs/ompl-log.md): value types,
ENUM indices, property names usable as SQL columns, run counts that agree with
"runs per planner", and planner names used once.

    python3 tests/reference/ompl_log_check.py LOG

Exit 0 prints one line of JSON:
    {"experiment": NAME, "planners": {PLANNER: RUNS}, "properties": {PLANNER: [PROPERTY, ...]}}
Exit 1 prints one line: LOG:LINE: expected WHAT.
Standard library only.
"""
import argparse
import json
import re
import sys

TYPES = ("BOOLEAN", "INTEGER", "REAL", "ENUM", "STRING")
INT = r"-?[0-9]+"
NUM = r"-?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?"
COLUMN = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?: [A-Za-z0-9_]+)*")
IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
# Built-in columns of the statistics script's experiments and runs tables.
EXPERIMENT_COLUMNS = {"id", "name", "totaltime", "timelimit", "memorylimit", "runcount",
                      "version", "hostname", "cpuinfo", "date", "seed", "setup"}
RUN_COLUMNS = {"id", "experimentid", "plannerid"}


class LogError(Exception):
    def __init__(self, line, expected):
        super().__init__(expected)
        self.line = line
        self.expected = expected


class Lines:
    """The log's lines with a cursor; `number` is the 1-based number of the last line taken."""

    def __init__(self, lines):
        self.lines = lines
        self.number = 0

    def peek(self):
        return self.lines[self.number] if self.number < len(self.lines) else None

    def take(self, expected):
        if self.number >= len(self.lines):
            raise LogError(self.number + 1, expected + " (the file ends here)")
        self.number += 1
        return self.lines[self.number - 1]

    def fail(self, expected):
        raise LogError(self.number, expected)

    def match(self, pattern, expected):
        """Takes a line that must match `pattern` whole; returns the match."""
        m = re.fullmatch(pattern, self.take(expected))
        if m is None:
            self.fail(expected)
        return m

    def match_optional(self, pattern):
        """Takes the next line only when it matches `pattern` whole."""
        line = self.peek()
        m = re.fullmatch(pattern, line) if line is not None else None
        if m is not None:
            self.number += 1
        return m

    def count(self, suffix, expected):
        return int(self.match("([0-9]+)" + re.escape(suffix), expected).group(1))


def read_lines(path):
    try:
        with open(path, "rb") as f:
            data = f.read()
    except OSError as err:
        raise LogError(0, "a readable file (%s)" % err.strerror)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as err:
        raise LogError(data.count(b"\n", 0, err.start) + 1, "UTF-8 text")
    if not text:
        raise LogError(1, "a log, not an empty file")
    if "\r" in text:
        # Python's universal newlines would take it as a line break.
        raise LogError(text.count("\n", 0, text.index("\r")) + 1, "EOL without carriage return")
    lines = text.split("\n")
    if lines[-1] != "":
        raise LogError(len(lines), "EOL at the end of the last line")
    return lines[:-1]


def check_value(lines, value, ptype, enum_size, where):
    """A run value by the grammar's data rule and its column's type; '' is no value."""
    if value == "":
        return
    ok = {
        "BOOLEAN": value in ("0", "1"),
        "INTEGER": re.fullmatch(INT, value) is not None,
        "REAL": re.fullmatch(NUM, value) is not None or value in ("inf", "nan"),
        "ENUM": re.fullmatch("[0-9]+", value) is not None and int(value) < (enum_size or 0),
        # graspkit's extension: the statistics script reads "nan" and "inf" as no value.
        "STRING": value == value.strip() and value not in ("nan", "inf"),
    }[ptype]
    if not ok:
        what = {"BOOLEAN": "0 or 1", "INTEGER": "an integer", "REAL": "a number, inf or nan",
                "ENUM": "an index below %s" % enum_size, "STRING": "a string that is not nan or"
                " inf, without surrounding spaces"}[ptype]
        lines.fail("%s: %s, not %r" % (where, what, value))


def read_multiline(lines, what):
    text = ""
    while True:
        line = lines.take('"|>>>" closing the ' + what)
        if line == "|>>>":
            break
        text += line + "\n"
    if not text:
        lines.fail("at least one line of " + what + ' before "|>>>"')
    return text


def read_parameters(lines):
    m = lines.match_optional("([0-9]+) experiment properties")
    if m is None:
        return
    count = int(m.group(1))
    if count == 0:
        lines.fail("at least one experiment property after the count line")
    seen = set()
    for _ in range(count):
        p = lines.match(r"(\S+) (BOOLEAN|INTEGER|REAL) = (\S+)",
                        '"<name> <BOOLEAN|INTEGER|REAL> = <num>" (%d experiment properties)'
                        % count)
        name, ptype, value = p.groups()
        if not IDENT.fullmatch(name) or name.lower() in EXPERIMENT_COLUMNS | seen:
            lines.fail("an experiment property name usable as a new SQL column, not %r" % name)
        seen.add(name.lower())
        typed = {"BOOLEAN": value in ("0", "1"), "INTEGER": re.fullmatch(INT, value) is not None,
                 "REAL": re.fullmatch(NUM, value) is not None}[ptype]
        if not typed:
            lines.fail("a num of type %s as the value of %s, not %r" % (ptype, name, value))


def read_preamble(lines):
    lines.match_optional(r"\S+ version \S+")
    name = lines.match(r"Experiment (\S+)", '"Experiment <name>"').group(1)
    read_parameters(lines)
    lines.match(r"Running on \S+", '"Running on <host>"')
    lines.match(r"Starting at \S.*", '"Starting at <date>"')
    lines.match(re.escape("<<<|"), '"<<<|" opening the setup')
    read_multiline(lines, "setup")
    if lines.match_optional(re.escape("<<<|")):
        read_multiline(lines, "CPU info")
    lines.match("[0-9]+ is the random seed", '"<int> is the random seed"')
    lines.match(NUM + " seconds per run", '"<float> seconds per run"')
    lines.match(NUM + " MB per run", '"<float> MB per run"')
    m = lines.match_optional("([0-9]+) runs per planner")
    run_count = int(m.group(1)) if m else None
    lines.match(NUM + " seconds spent to collect the data",
                '"<float> seconds spent to collect the data"')
    return name, run_count, read_enums(lines)


def read_enums(lines):
    enums = {}
    m = lines.match_optional("([0-9]+) enum type")
    if m is None:
        return enums
    count = int(m.group(1))
    if count == 0:
        lines.fail("at least one enum after the count line")
    for _ in range(count):
        parts = lines.take('"<name>|<value>|..." (%d enums)' % count).split("|")
        if len(parts) < 2 or not IDENT.fullmatch(parts[0]) or parts[0] in enums or \
                any(not v or v != v.strip() for v in parts[1:]):
            lines.fail('"<name>|<value>|..." with a new enum name and non-empty values (%d enums)'
                       % count)
        enums[parts[0]] = len(parts) - 1
    return enums


def read_properties(lines, count, what, enums):
    """The `count` property lines after the line "<count> <what> for each run"."""
    if count == 0:
        lines.fail("at least one of the %s for each run" % what)
    properties, columns = [], set()
    for _ in range(count):
        m = lines.match("(.+) (%s)" % "|".join(TYPES),
                        '"<name> <%s>" (%d %s)' % ("|".join(TYPES), count, what))
        name, ptype = m.groups()
        column = name.replace(" ", "_")
        if not COLUMN.fullmatch(name) or column.lower() in RUN_COLUMNS | columns:
            lines.fail("a property name usable as a new SQL column, not %r" % name)
        if ptype == "ENUM" and column not in enums:
            lines.fail("an enum named %r declared for the ENUM property" % column)
        columns.add(column.lower())
        properties.append((name, ptype, enums.get(column)))
    return properties


def read_runs(lines, properties):
    count = lines.count(" runs", '"<int> runs" after %d properties' % len(properties))
    if count == 0:
        lines.fail("at least one run")
    for run in range(count):
        expected = 'run %d of %d: %d values, each followed by "; "' % (run, count, len(properties))
        line = lines.take(expected)
        values = line[:-2].split("; ")
        if not line.endswith("; ") or len(values) != len(properties):
            lines.fail(expected)
        for value, (name, ptype, enum_size) in zip(values, properties):
            check_value(lines, value, ptype, enum_size, "run %d, %s" % (run, name))
    return count


def read_progress(lines, runs):
    """The optional progress block, in the form OMPL writes: samples of "v,v,...," each ended
    by ';' (the grammar leaves out the last ';'); a run without samples is an empty line."""
    if lines.match_optional(re.escape(".")):
        return
    m = lines.match_optional("([0-9]+) progress properties for each run")
    if m is None:
        lines.take('"." ending the planner')
        lines.fail('"." ending the planner, or "<int> progress properties for each run"')
    properties = read_properties(lines, int(m.group(1)), "progress properties", {})
    count = lines.count(" runs", '"<int> runs" of progress data')
    if count != runs:
        lines.fail("progress data for the %d runs of the planner, not %d" % (runs, count))
    data = "(?:%s|inf|nan|)," % NUM
    sample = "(?:%s){%d}" % (data, len(properties))
    for _ in range(count):
        lines.match("(?:%s(?:;%s)*;?)?" % (sample, sample),
                    "progress samples of %d values, each value ended by ',' and each sample by ';'"
                    % len(properties))
    lines.match(re.escape("."), '"." ending the planner')


def check(path):
    lines = Lines(read_lines(path))
    name, run_count, enums = read_preamble(lines)
    planner_count = lines.count(" planners", '"<int> planners"')
    if planner_count == 0:
        lines.fail("at least one planner")
    planners, properties = {}, {}
    for _ in range(planner_count):
        planner = lines.match(r"\S+", "a planner name (%d planners)" % planner_count).group(0)
        if planner in planners:
            lines.fail("a planner name not used before, not %r" % planner)
        common = lines.count(" common properties", '"<int> common properties"')
        for _ in range(common):
            lines.match(r"[^=; ](?:[^=;]*[^=; ])? = [^\s;]+",
                        '"<name> = <value>" (%d common properties)' % common)
        count = lines.count(" properties for each run", '"<int> properties for each run"')
        props = read_properties(lines, count, "properties", enums)
        runs = read_runs(lines, props)
        if run_count and runs != run_count:
            lines.fail('%d runs as in "%d runs per planner", not %d'
                       % (run_count, run_count, runs))
        read_progress(lines, runs)
        planners[planner] = runs
        properties[planner] = [p[0] for p in props]
    if lines.peek() is not None:
        lines.take("")
        lines.fail("the end of the file after %d planners" % planner_count)
    return {"experiment": name, "planners": planners, "properties": properties}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("log")
    args = parser.parse_args()
    try:
        summary = check(args.log)
    except LogError as err:
        print("%s:%d: expected %s" % (args.log, err.line, err.expected))
        return 1
    print(json.dumps(summary))
    return 0


if __name__ == "__main__":
    sys.exit(main())
