#!/bin/sh
# Fuzz one target for SECONDS (default 600) from the committed corpus and the repository's
# seed files, then minimise the corpus back into fuzz/corpus/TARGET (docs/fuzzing.md).
# Needs nightly Rust and cargo-fuzz (cargo install cargo-fuzz). With FUZZ_BIN=DIR the
# target binaries already built in DIR are run (so later source edits do not rebuild them).
# usage: fuzz/run.sh TARGET [SECONDS]
set -eu
t=$1; secs=${2:-600}
here=$(cd "$(dirname "$0")" && pwd)
cd "$here"
if [ -z "${FUZZ_BIN:-}" ]; then
  cargo +nightly fuzz build "$t"
  FUZZ_BIN="$here/target/x86_64-unknown-linux-gnu/release"
fi
bin="$FUZZ_BIN/$t"
sh ./seed.sh "$t"
mkdir -p "corpus/$t" "target/work/$t" "artifacts/$t"
cp corpus/"$t"/* "target/work/$t/" 2>/dev/null || true
# one process, 10 s and 2 GiB per input at most; the log's last `#N DONE cov: ... exec/s`
# line is what docs/fuzzing.md reports. A crash stops the run (set -e) before the merge.
case $t in osim|checkpoint) max_len=65536 ;; *) max_len=1048576 ;; esac
limits="-timeout=10 -rss_limit_mb=2048 -max_len=$max_len"
# shellcheck disable=SC2086
"$bin" "target/work/$t" "target/seeds/$t" -max_total_time="$secs" $limits -print_final_stats=1 \
  -artifact_prefix="$here/artifacts/$t/"
rm -rf "corpus/$t.new"; mkdir -p "corpus/$t.new"
# shellcheck disable=SC2086
# minimised by edges alone (-use_counters=0: hit counts would keep several times more inputs
# for the same code reached; the corpus is committed)
"$bin" -merge=1 -use_counters=0 "corpus/$t.new" "target/work/$t" "target/seeds/$t" $limits > "target/work/$t.merge.log" 2>&1
if [ -n "$(ls "corpus/$t.new")" ]; then rm -rf "corpus/$t"; mv "corpus/$t.new" "corpus/$t"; fi
echo "corpus/$t: $(ls "corpus/$t" | wc -l) inputs, $(du -sk "corpus/$t" | cut -f1) KiB"
