#!/usr/bin/env bash
# Train the manifold, then the sampler, on a GPU (or any device) in calls of a fixed time budget each; every call
# resumes where the last one stopped, so a machine lent for a quarter of an hour in 10-minute commands is fully used.
#
#   tools/train_gpu.sh OUT DATA [SECONDS]
#
#   OUT      run folder (outside the repository): OUT/cache, OUT/manifold, OUT/sampler, OUT/calls.jsonl
#   DATA     a training cache (`rsmt prepare` + `rsmt label-phase`), or a Bandai dataset-2 folder or .tar.gz,
#            prepared into OUT/cache on the first call
#   SECONDS  this call's budget (default 540, under a 10-minute command limit)
#
# Environment (defaults): RSMT_DEVICE (cuda), NPROC (1; >1 runs torchrun with NCCL), BATCH (256), STYLE_CLIPS (8),
# LR (the trainers' default), MANIFOLD_STEPS (7500), SAMPLER_STEPS (1875), CHECKPOINT_EVERY (250), PYTHON (python3).
# The defaults train both models on 10x the windows of the bundled ones (6000 x 32 and 1500 x 32).
#
# A stage stopped by the budget saves its checkpoint at the step reached (the trainer handles SIGTERM), the call
# exits 0 and says so; the next call continues it with --resume. A finished stage leaves OUT/<stage>/DONE.
# Each call appends what it did (time, host, device, stage, step) to OUT/calls.jsonl: where each checkpoint came from.
set -euo pipefail

if [ $# -lt 2 ]; then
    sed -n '2,19p' "$0" >&2
    exit 2
fi
OUT=$1
DATA=$2
BUDGET=${3:-540}
DEVICE=${RSMT_DEVICE:-cuda}
NPROC=${NPROC:-1}
BATCH=${BATCH:-256}
STYLE_CLIPS=${STYLE_CLIPS:-8}
MANIFOLD_STEPS=${MANIFOLD_STEPS:-7500}
SAMPLER_STEPS=${SAMPLER_STEPS:-1875}
CHECKPOINT_EVERY=${CHECKPOINT_EVERY:-250}
PYTHON=${PYTHON:-python3}
START=$SECONDS
mkdir -p "$OUT"

rsmt() { "$PYTHON" -m rsmt "$@"; }
left() { echo $((BUDGET - (SECONDS - START))); }

DEVICE_NAME=
log_call() {  # stage, status
    local step=null
    if [ -f "$OUT/$1/checkpoint.safetensors" ]; then  # from the file's header: no torch to import
        step=$("$PYTHON" -c "import json, sys; from safetensors import safe_open; \
print(json.loads(safe_open(sys.argv[1], 'numpy').metadata()['meta'])['step'])" "$OUT/$1/checkpoint.safetensors")
    fi
    if [ -z "$DEVICE_NAME" ]; then  # once a call: importing torch takes seconds
        DEVICE_NAME=$("$PYTHON" -c "import torch; \
print(torch.cuda.get_device_name() if torch.cuda.is_available() else 'cpu')")
    fi
    printf '{"time": "%s", "host": "%s", "device": "%s", "stage": "%s", "status": "%s", "step": %s}\n' \
        "$(date -u +%FT%TZ)" "$(hostname)" "$DEVICE_NAME" "$1" "$2" "$step" >>"$OUT/calls.jsonl"
    echo "$1: $2 at step $step"
}

# --- data ---------------------------------------------------------------------------------------------------------
CACHE=$DATA
if [ ! -f "$DATA/meta.json" ]; then
    CACHE=$OUT/cache
    if [ ! -f "$CACHE/phase.npz" ]; then
        ROOT=$DATA
        if [ -f "$DATA" ]; then
            mkdir -p "$OUT/raw"
            tar -xzf "$DATA" -C "$OUT/raw"
            ROOT=$(find "$OUT/raw" -mindepth 1 -maxdepth 1 -type d | head -n 1)
        fi
        rsmt prepare --dataset bandai --root "$ROOT" --out "$CACHE"
        rsmt label-phase --data "$CACHE"
    fi
fi

# --- one stage: train until done or out of budget -----------------------------------------------------------------
stage() {  # name, then the `rsmt train` arguments
    local name=$1
    shift
    [ -f "$OUT/$name/DONE" ] && return 0
    local budget
    budget=$(left)
    if [ "$budget" -lt 30 ]; then
        log_call "$name" "not started: budget used"
        exit 0
    fi
    local resume=()
    [ -f "$OUT/$name/checkpoint.safetensors" ] && resume=(--resume)
    local launch=("$PYTHON" -m rsmt)
    [ "$NPROC" -gt 1 ] && launch=("$PYTHON" -m torch.distributed.run --standalone --nproc_per_node "$NPROC" -m rsmt)
    local rc=0
    timeout --kill-after=60 "$budget" "${launch[@]}" train "$@" --out "$OUT/$name" --device "$DEVICE" \
        --checkpoint-every "$CHECKPOINT_EVERY" "${resume[@]}" || rc=$?
    if [ $rc -eq 0 ]; then
        touch "$OUT/$name/DONE"
        log_call "$name" "done"
    elif [ $rc -eq 124 ]; then
        log_call "$name" "stopped by the budget; call again to resume"
        exit 0
    else
        log_call "$name" "failed (exit $rc)"
        exit $rc
    fi
}

lr=()
[ -n "${LR:-}" ] && lr=(--lr "$LR")
stage manifold manifold --data "$CACHE" --steps "$MANIFOLD_STEPS" --batch-size "$BATCH" "${lr[@]}"
stage sampler sampler --data "$CACHE" --manifold "$OUT/manifold" --steps "$SAMPLER_STEPS" --batch-size "$BATCH" \
    --style-clips "$STYLE_CLIPS" "${lr[@]}"
echo "all stages done: $OUT/manifold, $OUT/sampler (bundle with tools/bundle_run.py)"
