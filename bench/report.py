"""What every evaluation prints: its Markdown table, then its result as one JSON line (also
written to --json when given)."""

from __future__ import annotations

import json
from pathlib import Path


def emit(lines: list[str], result: dict, json_path: Path | None) -> None:
    print("\n".join(lines))
    text = json.dumps(result)
    if json_path:
        json_path.write_text(text + "\n")
    print(text)
