# The two commands a user or CI ever runs. Both set up first (idempotent, fast when nothing changed).
.PHONY: setup demo test constraints peers train-env

setup:
	@bash scripts/setup.sh

demo: setup
	.venv/bin/dance demo

test: setup
	@bash scripts/test.sh

constraints: setup
	.venv/bin/python -m pip freeze --all --exclude-editable | grep -v '^pip==' > constraints.txt

# The peers the evaluations compare with, and the networks' training venv: not dependencies of the
# workspace. torch asks for a newer setuptools than colcon allows (< 80), so it is not constrained
# here, and the workspace venv gets its own back after. BeatNet pins a numba with no Python 3.11
# wheel: it goes in without its dependencies (librosa's numba serves it).
SETUPTOOLS := $(shell grep '^setuptools==' constraints.txt)

peers: setup
	grep -v '^setuptools==' constraints.txt > .venv/constraints-peers.txt
	.venv/bin/pip install -q -r bench/requirements-peers.txt -c .venv/constraints-peers.txt
	.venv/bin/pip install -q --no-deps BeatNet==1.1.3
	.venv/bin/pip install -q $(SETUPTOOLS)

train-env:
	python3.11 -m venv .venv-train
	grep -v '^setuptools==' constraints.txt > .venv-train/constraints-train.txt
	.venv-train/bin/pip install -q -r scripts/requirements-train.txt -c .venv-train/constraints-train.txt
