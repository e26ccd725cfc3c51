#!/usr/bin/env bash
# Start-up time of the workstation to its main window (docs/performance.md): starts Xvfb, launches
# `rehabmotion` with a fresh data folder (so it creates its database, as on a first start) and the
# simulated suit, and measures the wall time until a top-level window titled RehabMotion is mapped
# (polled every 10 ms with xwininfo). Prints one line per run, then the median.
#   tests/bench/startup_time.sh [path/to/rehabmotion] [runs]
set -euo pipefail
app="${1:-build/ci/app/rehabmotion}"
runs="${2:-5}"
display=":$(( 90 + RANDOM % 100 ))"
Xvfb "$display" -screen 0 1280x800x24 >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null || true' EXIT
for _ in $(seq 100); do xwininfo -display "$display" -root >/dev/null 2>&1 && break; sleep 0.05; done
times=()
for run in $(seq "$runs"); do
    home="$(mktemp -d)"
    start=$(date +%s%N)
    DISPLAY="$display" HOME="$home" XDG_DATA_HOME="$home/data" XDG_CONFIG_HOME="$home/config" \
        QT3D_RENDERER=opengl "$app" >/dev/null 2>&1 &
    pid=$!
    shown=""
    for _ in $(seq 3000); do
        if xwininfo -display "$display" -root -tree 2>/dev/null | grep -q '"RehabMotion'; then
            shown=$(( ($(date +%s%N) - start) / 1000000 ))
            break
        fi
        kill -0 "$pid" 2>/dev/null || break
        sleep 0.01
    done
    kill "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
    rm -rf "$home"
    if [ -z "$shown" ]; then
        echo "run $run: no main window within 30 s" >&2
        exit 1
    fi
    echo "run $run: main window after ${shown} ms"
    times+=("$shown")
done
printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR]=$1} END {print "median: " a[int((NR+1)/2)] " ms of " NR " runs"}'
