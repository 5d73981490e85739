# The two commands a user or CI ever runs. Both set up first (idempotent, fast when nothing changed).
.PHONY: setup demo test constraints

setup:
	@bash scripts/setup.sh

demo: setup
	.venv/bin/dance demo

test: setup
	@bash scripts/test.sh

constraints: setup
	.venv/bin/python -m pip freeze --all --exclude-editable | grep -v '^pip==' > constraints.txt
