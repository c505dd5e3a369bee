#!/usr/bin/env bash
# Unpack what scripts/train_gpu.sh sent back (gpu-models.tgz.part*) into models/ and runs/gpu/, and
# re-export each shipped policy's ONNX file here (with its ONNX Runtime check).
# Usage: scripts/unpack_gpu.sh DIR_WITH_PARTS [MODELS_DIR (default models)]
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=${1:?give the folder that holds gpu-models.tgz.part*}
MODELS=${2:-models}
LOGNAV=${LOGNAV:-.venv/bin/lognav}
TMP=$(mktemp -d)
cat "$SRC"/gpu-models.tgz.part* | tar -C "$TMP" -xzf -
mkdir -p "$MODELS" runs/gpu
cp -r "$TMP"/runs/. runs/gpu/
for pt in "$TMP"/models/*.pt; do
  name=$(basename "$pt" .pt)
  cp "$TMP/models/$name".{pt,md,csv,png} "$MODELS"/
  "$LOGNAV" export --policy "$MODELS/$name.pt" --out "$MODELS/$name.onnx"
done
rm -rf "$TMP"
echo "unpacked into $MODELS and runs/gpu"
