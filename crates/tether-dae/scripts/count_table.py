"""Writes the committed reference-count tables of tests/data/ (shared by compare_ida.py and
compare_lsode.py): one line per row, `key f_evals jac_evals err/tol`, after two comment lines."""
import os


def write_counts(name, source, f_meaning, rows):
    path = os.path.join(os.path.dirname(__file__), "..", "tests", "data", name)
    with open(path, "w") as out:
        out.write(f"# {source}\n")
        out.write(f"# row f_evals({f_meaning}) jac_evals err/tol\n")
        for key, f, j, err in rows:
            out.write(f"{key} {f} {j} {err:.3f}\n")
    print(f"wrote {os.path.normpath(path)}")
