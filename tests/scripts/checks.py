"""A list of named checks for the script tests: each records whether it held; report() prints the
ones that failed and returns the exit status."""


class Checks:
    def __init__(self, prefix=""):
        self.prefix = prefix  # what a failed message is about, e.g. "docs/STRESS.md: "
        self.results = []

    def __call__(self, condition, message):
        self.results.append((bool(condition), message))
        return bool(condition)

    def report(self):
        failed = [m for ok, m in self.results if not ok]
        for message in failed:
            print(f"FAILED: {self.prefix}{message}")
        print(f"{len(self.results) - len(failed)} checks passed, {len(failed)} failed")
        return 1 if failed else 0


SKIP = 77  # CTest SKIP_RETURN_CODE of the script tests


def in_ci():
    """Whether the environment says CI (CI set, and not 0/false)."""
    import os
    return os.environ.get("CI", "") not in ("", "0", "false", "FALSE", "False")


def missing(why):
    """A dependency of the test is missing: SKIPPED (77) with the reason, or under CI a failure (1)."""
    if in_ci():
        print(f"FAILED: under CI (CI={__import__('os').environ.get('CI')}) this test must run: {why}")
        return 1
    print(f"SKIPPED: {why}")
    return SKIP
