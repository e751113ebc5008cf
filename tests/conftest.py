import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = ROOT / "scenarios"

import pytest
import yaml


@pytest.fixture
def paper_doc():
    """The bundled paper workspace (Fig. 1) as a document."""
    return yaml.safe_load((SCENARIOS / "paper-two-docks.yaml").read_text())
