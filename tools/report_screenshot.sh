#!/usr/bin/env bash
# Render an analysis report in headless Chromium and save a screenshot, to check by eye that
# the bands and curves show. Needs Chromium (Debian: apt-get install chromium). Not part of CI.
# Usage: tools/report_screenshot.sh RESULT/analysis/report.html out.png
set -euo pipefail
html=$(realpath "$1")
out=${2:-report.png}
chromium --headless --no-sandbox --disable-gpu --window-size=1200,2400 --screenshot="$out" "file://$html"
echo "wrote $out"
