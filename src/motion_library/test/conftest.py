"""The tests' own fixtures module (humanoids.py) is imported by name."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
