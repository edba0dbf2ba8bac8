"""Stored SHA-256 digests of outputs, one `digest  key` line each: the comparison and the update
shared by check_simulation_outputs.py and check_solve_outputs.py."""
import pathlib


def compare_or_update(actual: dict, digests: pathlib.Path, update: bool, what: str) -> int:
    """Writes `actual` to `digests` when updating; else prints every key that differs, is missing
    from the stored copy or is no longer produced, and returns the exit status (1 on any)."""
    if update:
        digests.write_text("".join(f"{value}  {key}\n" for key, value in sorted(actual.items())))
        print(f"wrote {len(actual)} digests to {digests}")
        return 0
    stored = dict(reversed(line.split("  ", 1)) for line in digests.read_text().split("\n") if line)
    failures = [f"{key}: missing from {digests.name}" for key in actual if key not in stored]
    failures += [f"{key}: no longer produced" for key in stored if key not in actual]
    failures += [f"{key}: differs from the stored copy" for key in actual
                 if key in stored and stored[key] != actual[key]]
    for failure in failures:
        print(failure)
    print(f"{len(actual) - len(failures)} of {len(actual)} {what} as stored")
    return 1 if failures else 0
