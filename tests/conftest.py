import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"

import os

import pytest
import yaml
from hypothesis import settings

# Property tests draw the same examples on every run (the suite's other random tests use fixed
# seeds too), so CI on a fresh clone is reproducible; HYPOTHESIS_PROFILE=explore draws new ones.
settings.register_profile("deterministic", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "deterministic"))


@pytest.fixture
def paper_doc():
    """The bundled paper workspace (Fig. 1) as a document."""
    return yaml.safe_load((SCENARIOS / "paper-two-docks.yaml").read_text())
