#!/usr/bin/env bash
# Times `reknit validate` on the Disco corpus: whole process, with and without the JavaScript pass.
# Rerun after changes to the loader; write the figures into docs/MODELS.md with the machine described.
set -euo pipefail
repo="$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")/.." && pwd)"
corpus="$repo/../shared/corpus/disco-models"
runs="${RUNS:-5}"
[[ -d "$corpus" ]] || { echo "bench-validate: $corpus is absent" >&2; exit 2; }
"$repo/scripts/reknit" --version >/dev/null   # builds the jar if needed, outside the timings
jar="$repo/target/reknit-0.1.0-SNAPSHOT.jar"

disco=("$corpus/disco/Disco.xml")
for f in "$corpus"/disco/*.xml; do
    case "$(basename "$f")" in Disco.xml|schemas.xml) ;; *) disco+=("$f") ;; esac
done
single=("$corpus/task/ABC.xml")

time_runs() {
    local label="$1"; shift
    local best=999999 total=0
    for ((i = 0; i < runs; i++)); do
        local start end ms
        start=$(date +%s%N)
        java -jar "$jar" validate "$@" >/dev/null || true
        end=$(date +%s%N)
        ms=$(( (end - start) / 1000000 ))
        total=$((total + ms)); (( ms < best )) && best=$ms
    done
    printf '%-45s best %6d ms   mean %6d ms   (%d runs)\n' "$label" "$best" "$((total / runs))" "$runs"
}

echo "machine: $(nproc) cores, $(java -version 2>&1 | head -1)"
time_runs "one small model, --no-script-check" --no-script-check "${single[@]}"
time_runs "one small model, with JS pass" "${single[@]}"
time_runs "disco/ folder (${#disco[@]} files), --no-script-check" --no-script-check "${disco[@]}"
time_runs "disco/ folder (${#disco[@]} files), with JS pass" "${disco[@]}"
