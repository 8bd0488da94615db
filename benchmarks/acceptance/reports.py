"""What the table scripts of this folder share: reading symmat_optimize --report files and the
spread of a list of reductions, printed as Markdown."""
import json
import os
import statistics


def read_report(folder, name):
    """The report NAME.json in FOLDER, as a dict."""
    with open(os.path.join(folder, name + ".json")) as f:
        return json.load(f)


def held_out_loads(report):
    """The loads of a report that training never used: {name: entry}."""
    return {k: v for k, v in report["loads"].items() if v["held_out"]}


def spread(values, below=1.0):
    """(median, smallest, how many are below `below`) of a non-empty list."""
    return statistics.median(values), min(values), sum(1 for x in values if x < below)


def markdown_header(columns):
    return "| " + " | ".join(columns) + " |\n" + "|---" * len(columns) + "|"


def markdown_row(cells):
    return "| " + " | ".join(str(c) for c in cells) + " |"
