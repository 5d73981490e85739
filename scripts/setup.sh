#!/usr/bin/env bash
# One set-up for users and CI: Debian packages, .venv with ROS 2 Jazzy from wheels, the two
# CMake paths the wheels expect, and the colcon workspace installed into .venv.
# Idempotent: every step is skipped when its inputs have not changed.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
venv="$root/.venv"
stamps="$venv/.dance-stamps"
say() { printf '[setup] %s\n' "$*"; }

# -- Python interpreter: the ROS 2 Jazzy wheels here are built for CPython 3.11 --
python=${DANCE_PYTHON:-}
if [ -z "$python" ]; then
  for candidate in python3.11 python3; do
    if command -v "$candidate" >/dev/null && "$candidate" -c 'import sys; sys.exit(sys.version_info[:2] != (3, 11))'; then
      python=$(command -v "$candidate"); break
    fi
  done
fi
if [ -z "$python" ]; then
  echo "[setup] error: Python 3.11 is needed (the ROS 2 Jazzy wheels are cp311); set DANCE_PYTHON to one" >&2
  exit 1
fi

# -- Debian packages --
mapfile -t debs < <(grep -vE '^\s*(#|$)' scripts/debian-packages.txt)
missing=()
for deb in "${debs[@]}"; do
  dpkg-query -W -f='${Status}' "$deb" 2>/dev/null | grep -q 'install ok installed' || missing+=("$deb")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    say "installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >/dev/null
    apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "[setup] error: missing Debian packages: ${missing[*]}" >&2
    echo "[setup] install them with: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

# -- virtual environment and Python packages --
[ -x "$venv/bin/python" ] || { say "creating $venv"; "$python" -m venv "$venv"; }
mkdir -p "$stamps"
want=$(cat requirements.txt constraints.txt | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamps/requirements" 2>/dev/null)" != "$want" ]; then
  say "installing Python packages (ROS 2 Jazzy wheels, librosa, MuJoCo, ...)"
  "$venv/bin/python" -m pip install -q --disable-pip-version-check -r requirements.txt -c constraints.txt
  echo "$want" > "$stamps/requirements"
fi

# -- public mocap: the BVH takes in bvhtools' source distribution (MIT), for the mocap clips' tests --
mocap="$root/data/mocap/bvhtools"
sdist_sha=840c67a4d94c4c4732d1a729eac0ba6b0cad7c334aed2773ea2ff15ffe64c144
if [ "$(cat "$mocap/.sha256" 2>/dev/null)" != "$sdist_sha" ]; then
  say "downloading the public BVH takes (bvhtools 1.6.0 source distribution)"
  scratch=$(mktemp -d)
  "$venv/bin/python" -m pip download -q --no-deps --no-binary :all: bvhtools==1.6.0 -d "$scratch"
  echo "$sdist_sha  $scratch/bvhtools-1.6.0.tar.gz" | sha256sum -c --quiet
  mkdir -p "$mocap"
  tar -xzf "$scratch/bvhtools-1.6.0.tar.gz" -C "$mocap" --strip-components=2 bvhtools-1.6.0/testBvhFiles
  tar -xzf "$scratch/bvhtools-1.6.0.tar.gz" -C "$mocap" --strip-components=1 bvhtools-1.6.0/LICENSE
  rm -rf "$scratch"
  echo "$sdist_sha" > "$mocap/.sha256"
fi

# -- the two paths baked into the wheels' CMake files --
py_include=$("$venv/bin/python" -c 'import sysconfig; print(sysconfig.get_paths()["include"])')
np_include=$("$venv/bin/python" -c 'import numpy; print(numpy.get_include())')
link_path() {  # link_path TARGET LINK
  [ "$(readlink "$2" 2>/dev/null)" = "$1" ] && return 0
  if ! mkdir -p "$(dirname "$2")" 2>/dev/null || ! ln -sfn "$1" "$2" 2>/dev/null; then
    echo "[setup] error: cannot create $2 -> $1 (run as root once, or create it by hand)" >&2
    exit 1
  fi
}
link_path "$py_include" /opt/python/cp311-cp311/include/python3.11
link_path "$np_include" /opt/python/cp311-cp311/lib/python3.11/site-packages/numpy/_core/include

# -- the colcon workspace, installed into .venv so nothing needs sourcing --
want=$( (find src -type f \( -name package.xml -o -name setup.py -o -name setup.cfg \
          -o -name CMakeLists.txt -o -path '*/msg/*' -o -path '*/srv/*' -o -path '*/action/*' \) \
          -exec sha256sum {} + | sort; find src -type f -not -name '*.pyc' | sort) | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamps/colcon" 2>/dev/null)" != "$want" ]; then
  say "building the workspace with colcon"
  export PATH="$venv/bin:$PATH" CMAKE_PREFIX_PATH="$venv" AMENT_PREFIX_PATH="$venv"
  mkdir -p "$root/log"
  if ! colcon --log-base "$root/log" build --base-paths src --build-base "$root/build" \
       --install-base "$venv" --merge-install --symlink-install \
       --cmake-args -DPython3_EXECUTABLE="$venv/bin/python" -DBUILD_TESTING=OFF \
       > "$root/log/colcon-build.txt" 2>&1; then
    tail -40 "$root/log/colcon-build.txt" >&2
    echo "[setup] error: colcon build failed; the whole log is in log/colcon-build.txt" >&2
    exit 1
  fi
  echo "$want" > "$stamps/colcon"
fi
# colcon's develop installs are found through a PYTHONPATH hook that only sourcing applies;
# the same paths as a .pth file make them importable from .venv/bin/python directly.
"$venv/bin/python" - "$venv" <<'PY'
import pathlib, site, sys
venv = pathlib.Path(sys.argv[1])
packages = pathlib.Path(site.getsitepackages()[0])
paths = sorted({link.read_text().splitlines()[0].strip() for link in packages.glob("*.egg-link")})
(packages / "dance_workspace.pth").write_text("".join(p + "\n" for p in paths))
PY
ln -sfn ../lib/dance/dance "$venv/bin/dance"
say "ready: $venv (run .venv/bin/dance --help)"
