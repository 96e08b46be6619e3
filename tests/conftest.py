"""Shared pytest configuration: only the golden-image option (see tests/golden/README.md)."""
import pytest


def pytest_addoption(parser):
    parser.addoption(
        "--update-golden", action="store_true", default=False,
        help="rewrite tests/golden/*.png from the current renderer instead of comparing "
             "against them (the closed-form pixel checks still run)")


@pytest.fixture
def update_golden(request):
    """True when pytest was run with --update-golden."""
    return bool(request.config.getoption("--update-golden"))
