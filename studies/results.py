"""What every study shares: its command line's --csv FILE, and the one way a table is kept and shown
(tools/doc_tables.py): the rows written as CSV, the Markdown printed from that CSV."""
import csv
import math
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "tools"))
import doc_tables  # noqa: E402


def rows(path):
    """A CSV file's records, as dicts by its header."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def csv_option(args, count=1):
    """Removes `--csv FILE [FILE ...]` (count files) from args; returns the files (None when not given)."""
    if "--csv" not in args:
        return [None] * count
    at = args.index("--csv")
    files = args[at + 1:at + 1 + count]
    if len(files) != count:
        raise SystemExit(f"--csv needs {count} file name(s)")
    del args[at:at + 1 + count]
    return files


def file_option(args, name):
    """Removes `NAME FILE` (`--chart out.png`) from args; returns the file (None when not given)."""
    if name not in args:
        return None
    at = args.index(name)
    if at + 1 >= len(args):
        raise SystemExit(f"{name} needs a file name")
    path = args[at + 1]
    del args[at:at + 2]
    return path


def show(header, rows, csv_file):
    """Prints the table, keeping it as csv_file first when one is given (the docs' tables are those files)."""
    rows = [[str(cell) for cell in row] for row in rows]
    print(doc_tables.write_csv(csv_file, header, rows) if csv_file else doc_tables.markdown(header, rows), end="")


def pm(stat, digits=1):
    """A compare.json statistic as 'mean ± ci95'."""
    return f"{stat['mean']:.{digits}f} ± {stat['ci95']:.{digits}f}"


def mean_ci(values):
    """The mean and the half-width of its 95% interval (normal quantile)."""
    n = len(values)
    mean = sum(values) / n
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1)) if n > 1 else 0.0
    return mean, 1.96 * sd / math.sqrt(n)


def ci(values, digits=1):
    """Values as 'mean ± half-width of the 95% interval'."""
    mean, half = mean_ci(values)
    return f"{mean:.{digits}f} ± {half:.{digits}f}"
