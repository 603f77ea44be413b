# Sourced by scripts/regen and .ci/run: makes sure .venv holds the pinned CasADi.
# Defines $VENV_PYTHON. Exits 2 with a message saying what to do when it cannot.

repo_root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
VENV_DIR="$repo_root/.venv"
VENV_PYTHON="$VENV_DIR/bin/python"
REQUIREMENTS="$repo_root/derive/requirements.txt"
pinned_casadi=$(sed -n 's/^casadi==\([0-9.]*\).*/\1/p' "$REQUIREMENTS")

venv_fail() {
    echo "error: $1" >&2
    [ -n "${2:-}" ] && echo "  fix: $2" >&2
    exit 2
}

ensure_venv() {
    [ -n "$pinned_casadi" ] || venv_fail "$REQUIREMENTS does not pin casadi==<version>" \
        "put a line 'casadi==3.8.2' in $REQUIREMENTS"
    if [ ! -x "$VENV_PYTHON" ]; then
        local base_python=${PYTHON:-python3}
        command -v "$base_python" >/dev/null 2>&1 || venv_fail \
            "Python not found (looked for '$base_python' on PATH)" \
            "install Python 3.11, or set PYTHON=/path/to/python3.11"
        echo "==> creating .venv with $("$base_python" --version 2>&1)"
        "$base_python" -m venv "$VENV_DIR" || venv_fail "could not create $VENV_DIR" \
            "install the venv module (Debian: apt-get install python3-venv)"
    fi
    local found
    found=$("$VENV_PYTHON" -c 'import casadi; print(casadi.__version__)' 2>/dev/null || true)
    if [ -z "$found" ]; then
        echo "==> installing casadi==$pinned_casadi into .venv"
        "$VENV_PYTHON" -m pip install --quiet --disable-pip-version-check -r "$REQUIREMENTS" ||
            venv_fail "pip could not install casadi==$pinned_casadi" \
                "check network access to PyPI, then rerun"
        found=$("$VENV_PYTHON" -c 'import casadi; print(casadi.__version__)' 2>/dev/null || true)
    fi
    [ "$found" = "$pinned_casadi" ] || venv_fail \
        "CasADi $found is installed in .venv, but derive/ is pinned to $pinned_casadi" \
        "$VENV_PYTHON -m pip install -r derive/requirements.txt   (or: rm -rf .venv)"
}
