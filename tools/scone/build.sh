#!/usr/bin/env bash
# Build SCONE's command-line tool `sconecmd` (scone-core with OpenSim 3.3 and Simbody 3.5.4),
# the peer gaitsim is compared with (docs/scone.md, "SCONE as a peer"), from source trees
# given as arguments, into a cache folder outside the repository. Never downloads anything:
# bring the sources yourself (git clone, or a snapshot's git directory).
#
#   tools/scone/build.sh SCONE_CORE XO SPOT OPENSIM3 SIMBODY
#
# Each argument is PATH or PATH@REV: a work tree (a folder of files, built as it is) or a git
# directory (bare or not; REV defaults below), whose tree at REV is exported file by file,
# so that a snapshot lacking a few large binary files (Windows DLLs, a .docx, test .sto files
# that the build does not use) still builds. Default revisions, the ones this was tried with:
#   scone-core HEAD (tgeijten/scone-core 6a315db7, 2.4.4-RC-5); xo and spot the commits
#   scone-core pins as its submodules (40de7742, 3bd1d7c1); opensim3-scone HEAD (ffa32e4e);
#   simbody the tag Simbody-3.5.4 (73d463d3).
# CMake options are those of scone-core's own tools/unix_2b_build-simbody-fix,
# unix_2c_build-opensim3-fix and unix_2d_build-scone-core-hfd, with Lua, Python and Hyfydy off,
# and only the target sconecmd. About 36 min on 2 cores (Simbody 10, OpenSim 20, sconecmd 3).
#
# Output: $GAITSIM_SCONE_CACHE (default ~/.cache/gaitsim-scone) holds src/, build/, install/,
# sources.txt (each tree's path and commit) and prints the path of sconecmd last. A stage
# whose inputs did not change since its last success is skipped.
set -euo pipefail

if [[ $# -ne 5 ]]; then
  sed -n '2,12p' "$0" >&2
  exit 2
fi
cache=${GAITSIM_SCONE_CACHE:-$HOME/.cache/gaitsim-scone}
jobs=${JOBS:-$(nproc)}
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$cache"/{src,build,install}

need_tools() {
  local missing=()
  command -v cmake >/dev/null || missing+=(cmake)
  command -v make >/dev/null || missing+=(make)
  command -v g++ >/dev/null || missing+=(g++)
  command -v git >/dev/null || missing+=(git)
  command -v python3 >/dev/null || missing+=(python3)
  [[ -e /usr/lib/x86_64-linux-gnu/liblapack.so || -e /usr/lib/aarch64-linux-gnu/liblapack.so || -e /usr/lib/liblapack.so ]] || missing+=(liblapack-dev libblas-dev)
  if [[ ${#missing[@]} -gt 0 ]]; then
    if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null; then
      echo "build.sh: installing Debian's ${missing[*]}" >&2
      apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
    else
      echo "build.sh: needs ${missing[*]} (Debian: apt-get install ${missing[*]})" >&2
      exit 1
    fi
  fi
}

# is_git DIR: a git directory (bare or a work tree's .git)
is_git() { git -C "$1" rev-parse --git-dir >/dev/null 2>&1 && [[ "$(git -C "$1" rev-parse --is-bare-repository)" == true || ! -f "$1/CMakeLists.txt" ]]; }

# export NAME SPEC DEFAULT_REV: put the tree into $cache/src/NAME; prints its commit
export_tree() {
  local name=$1 spec=$2 default_rev=$3 path rev
  path=${spec%@*}
  rev=$default_rev
  [[ "$spec" == *@* ]] && rev=${spec##*@}
  if [[ ! -d "$path" ]]; then
    echo "build.sh: $name: no folder $path" >&2
    exit 1
  fi
  local dest=$cache/src/$name
  if is_git "$path"; then
    local commit
    commit=$(git -C "$path" rev-parse --verify -q "$rev^{commit}") || { echo "build.sh: $name: no revision $rev in $path" >&2; exit 1; }
    if [[ "$(cat "$dest/.commit" 2>/dev/null)" != "$commit" ]]; then
      rm -rf "$dest"
      python3 "$here/export_tree.py" "$path" "$commit" "$dest" >&2
      echo "$commit" > "$dest/.commit"
    fi
    echo "$commit"
  else
    rm -rf "$dest"
    mkdir -p "$dest"
    cp -a "$path"/. "$dest"/
    local commit
    commit=$(git -C "$path" rev-parse HEAD 2>/dev/null || echo "work tree, no commit")
    echo "$commit" > "$dest/.commit"
    echo "$commit"
  fi
}

# pinned SCONE_CORE_SPEC SUBMODULE: the commit scone-core pins for a submodule, if known
pinned() {
  local path=${1%@*} rev=HEAD
  [[ "$1" == *@* ]] && rev=${1##*@}
  if is_git "$path"; then git -C "$path" ls-tree "$rev" "submodules/$2" | awk '{print $3}'; fi
}

# stage NAME STAMP_INPUTS COMMAND...: run unless the same inputs built last time
stage() {
  local name=$1 inputs=$2
  shift 2
  if [[ "$(cat "$cache/build/$name.done" 2>/dev/null)" == "$inputs" ]]; then
    echo "build.sh: $name: up to date" >&2
    return
  fi
  echo "build.sh: $name: building ($(date +%H:%M))" >&2
  "$@"
  echo "$inputs" > "$cache/build/$name.done"
}

build_simbody() {
  cmake -S "$cache/src/simbody" -B "$cache/build/simbody" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$cache/install/simbody" -DCMAKE_INSTALL_RPATH="\$ORIGIN" \
    -DBUILD_EXAMPLES=OFF -DBUILD_TESTING=OFF -DCMAKE_POLICY_VERSION_MINIMUM=3.5 >&2
  cmake --build "$cache/build/simbody" --parallel "$jobs" --target install >&2
}

build_opensim3() {
  cmake -S "$cache/src/opensim3-scone" -B "$cache/build/opensim3" -DCMAKE_BUILD_TYPE=Release \
    -DSIMBODY_HOME="$cache/install/simbody" -DCMAKE_INSTALL_PREFIX="$cache/install/opensim3" \
    -DCMAKE_INSTALL_RPATH="\$ORIGIN" -DBUILD_TESTING=OFF -DBUILD_API_EXAMPLES=OFF -DBUILD_API_ONLY=OFF \
    -DCMAKE_POLICY_VERSION_MINIMUM=3.5 >&2
  cmake --build "$cache/build/opensim3" --parallel "$jobs" --target install >&2
}

build_scone() {
  local src=$cache/src/scone-core
  rm -rf "$src/submodules/xo" "$src/submodules/spot"
  mkdir -p "$src/submodules"
  cp -a "$cache/src/xo" "$src/submodules/xo"
  cp -a "$cache/src/spot" "$src/submodules/spot"
  cmake -S "$src" -B "$cache/build/scone" -DCMAKE_BUILD_TYPE=Release \
    -DOPENSIM_INSTALL_DIR="$cache/install/opensim3" -DOPENSIM_INCLUDE_DIR="$cache/install/opensim3/sdk/include" \
    -DSCONE_OPENSIM_3=ON -DSCONE_LUA=OFF -DSCONE_PYTHON=OFF -DSCONE_HYFYDY=OFF -DCMAKE_POLICY_VERSION_MINIMUM=3.5 >&2
  cmake --build "$cache/build/scone" --parallel "$jobs" --target sconecmd >&2
}

need_tools
c_scone=$(export_tree scone-core "$1" HEAD)
c_xo=$(export_tree xo "$2" "$(pinned "$1" xo)")
c_spot=$(export_tree spot "$3" "$(pinned "$1" spot)")
c_osim=$(export_tree opensim3-scone "$4" HEAD)
c_simbody=$(export_tree simbody "$5" Simbody-3.5.4)
{
  echo "scone-core $1 $c_scone"
  echo "xo $2 $c_xo"
  echo "spot $3 $c_spot"
  echo "opensim3-scone $4 $c_osim"
  echo "simbody $5 $c_simbody"
} > "$cache/sources.txt"
stage simbody "$c_simbody" build_simbody
stage opensim3 "$c_simbody $c_osim" build_opensim3
stage scone "$c_simbody $c_osim $c_scone $c_xo $c_spot" build_scone
bin=$(find "$cache/build/scone" -type f -name sconecmd -perm -u+x | head -1)
if [[ -z "$bin" ]]; then
  echo "build.sh: the build ended without a sconecmd in $cache/build/scone" >&2
  exit 1
fi
echo "build.sh: sources in $cache/sources.txt; run it with LD_LIBRARY_PATH=$cache/install/opensim3/lib:$cache/install/simbody/lib" >&2
echo "$bin"
