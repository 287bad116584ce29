#!/usr/bin/env bash
# tools/train/error-sheet.sh [PREDICTIONS.csv]: contact sheet of the default model's worst test mistakes (docs/images/perception-errors.png).
set -euo pipefail
cd "$(dirname "$0")/../.."
pred=${1:-data-build/default-predictions.csv}
thr=$(/usr/bin/python3 -c "import json;print(json.load(open('resources/models/parkbot-default.card.json'))['threshold'])")
args=()
while IFS=, read -r file label p tags; do
  args+=(-label "$label $p" "data-build/default-dataset/$file")
done < <(/usr/bin/python3 - "$pred" "$thr" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["set"] == "test"]
t = float(sys.argv[2])
fn = sorted([r for r in rows if r["label"] == "trash" and float(r["p_trash"]) < t], key=lambda r: float(r["p_trash"]))[:8]
fp = sorted([r for r in rows if r["label"] == "no-trash" and float(r["p_trash"]) >= t], key=lambda r: -float(r["p_trash"]))[:8]
for r in fn + fp:
    print(f'{r["file"]},{"missed" if r["label"] == "trash" else "false alarm"},{float(r["p_trash"]):.2f},{r["tags"].replace(";", " ")}')
PY
)
montage "${args[@]}" -font DejaVu-Sans -pointsize 11 -tile 8x -geometry 120x120+3+3 -depth 8 -colors 128 +dither PNG8:docs/images/perception-errors.png
echo "wrote docs/images/perception-errors.png"
