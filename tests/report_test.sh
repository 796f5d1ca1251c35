#!/usr/bin/env bash
# The report in a real browser (headless Chromium): a generated page renders
# its plots (speed, acceleration, jerk RMS), the x-y paths, the systems'
# overlay and the replay (with its trail and 1 m scale bar), names the
# operators of impasses, the slider moves the robot, no script error
# happens (the page's own #selftest checks, read from the DOM), and a
# screenshot is saved. Usage: report_test.sh NORM SOURCE_DIR OUT_DIR
set -euo pipefail
norm=$1 src=$2 out=$3
chromium=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chromium" ]; then
  if [ "${CI:-}" = true ]; then
    echo "report test: chromium is missing (tools/install-deps.sh installs it)"
    exit 1
  fi
  echo "report test: chromium is not installed: skipped"
  exit 77
fi
rm -rf "$out"
mkdir -p "$out"
"$norm" experiment "$src/examples/office/scenario-1.yaml" --systems norms-smooth,baseline-fast --seeds 1 \
  --norms "$src/norms/social-speed.norm" --samples 200 -o "$out" -q >/dev/null
flags=(--headless=new --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=5000)
result=$(timeout 120 "$chromium" "${flags[@]}" --dump-dom "file://$out/report.html#selftest" 2>/dev/null |
  grep -o 'SELFTEST [A-Z]*[^<]*' | head -1 || true)
echo "report test: ${result:-no self-test result in the page}"
timeout 120 "$chromium" "${flags[@]}" --window-size=1400,3600 --screenshot="$out/report.png" \
  "file://$out/report.html" 2>/dev/null
[ -s "$out/report.png" ] || { echo "report test: no screenshot"; exit 1; }
echo "report test: screenshot in $out/report.png"
[[ $result == "SELFTEST PASS"* ]]
