# Training settings for `cogtf-bench train` (section `model`: every driving row — TransFuser, the
# Cognitive TransFuser variants, AIM, CILRS) and `cogtf-bench train-aux ss|tl` (sections `ss`,
# `tl`: the auxiliary networks the fusion variants freeze). Fields: TrainingConfig in
# cogtf_bench/training/config.py. The profile names match the model rows' `profiles`.
# Not a model row: it has no `model` key, so list_model_configs() skips it.

quick:  # minutes on a 2-core laptop CPU: ~17k frames, 128 px inputs, width x0.25
  model:
    # 2 x 100 steps of batch 64 = 12.8k samples (≈0.8 of a pass over ≈15.8k training frames),
    # best.pt by the waypoint L1 of the two. bf16 autocast where the CPU has native bfloat16
    # (AVX512-BF16/AMX: 1.32x on top of channels_last; emulated on a Zen 2 it is 10x slower, so
    # float32 there), and NHWC: the hour's training budget (docs/benchmarks.md, "The quick
    # profile within the hour"). At 12.8k samples bf16 drove as float32 within the noise (Short-8
    # DS 57.60 vs 58.90, "The quick profile, fourth session").
    bf16: auto
    channels_last: true
    epochs: 2
    max_steps_per_epoch: 100
    batch_size: 64
    in_memory: true      # decode once: every row reads the same frames, the decoded copy is kept
    optimizer: adam
    lr: 5.0e-4           # 200 steps of a small model from scratch: 5x the paper's 1e-4 (quick only)
    workers: 0           # loading is ~10% of a step; on 2 cores a loader process only competes (measured 40 → 25 samples/s)
    threads: 2
    log_every: 20
    tl_label_frames: all # the paper; head_in_view masks the TL loss where the head is not in view (docs/conventions.md)
  ss:
    epochs: 2
    max_steps_per_epoch: 200   # ≈3.2k samples a pass: the hour's budget at ≈8k quick frames
    batch_size: 16
    lr: 1.0e-3           # a from-scratch segmentation net learns slowly at the paper's 1e-4
    image_size: 128      # = the quick models' image_size (the fused net sees the model input)
    workers: 0
    threads: 2
  tl:
    epochs: 2
    max_steps_per_epoch: 200
    batch_size: 16
    lr: 1.0e-3
    image_size: 128
    workers: 0
    threads: 2
  encoder:               # image-encoder pre-training on semantic labels (the ImageNet stand-in)
    epochs: 1
    max_steps_per_epoch: 150   # ≈2.4k samples: a minute or two on 2 cores
    batch_size: 16
    lr: 1.0e-3
    in_memory: false     # less than one pass: decoding everything first would cost more
    workers: 0
    threads: 2

paper:  # the paper's settings (Adam, lr 1e-4, batch 10); a GPU job
  model:
    epochs: 30
    batch_size: 10
    optimizer: adam
    lr: 1.0e-4
    workers: 2           # per training; the study runs train_concurrent (4) of them at once
    amp: true            # bfloat16 autocast where the GPU has it (H100/H200), else float16
    channels_last: true
    in_memory: true      # decoded once, uint8 (rgb, LiDAR counts, semantics): ≈ 390 kB/frame
    decode_all: true     # one copy every row reads (≈ 45 GiB for the ≈ 125k-frame collection)
    decoded_dir: /dev/shm/cogtf-decoded   # in RAM, mapped by every concurrent training; off the 64 GB disk
    memory_gib: 80
    slim_best: true      # best.pt without the Adam state
    keep_last: false     # last.pt (resume) removed when the run finishes
    log_every: 100
  ss:
    epochs: 40
    batch_size: 16
    optimizer: adamw
    lr: 1.0e-3
    weight_decay: 1.0e-4
    scheduler: cosine
    image_size: 256
    workers: 8
  tl:
    epochs: 40
    batch_size: 16
    optimizer: adamw
    lr: 1.0e-3
    weight_decay: 1.0e-4
    scheduler: cosine
    image_size: 256
    workers: 8
  encoder:
    epochs: 20
    batch_size: 32
    optimizer: adamw
    lr: 1.0e-3
    weight_decay: 1.0e-4
    scheduler: cosine
    workers: 8

paper-smoke:  # the paper's options at a tiny scale (two steps a job): envs/benchmark.yaml paper-smoke
  model:
    epochs: 1
    max_steps_per_epoch: 2
    max_val_batches: 1
    batch_size: 2
    optimizer: adam
    lr: 1.0e-4
    workers: 1           # a loader process, as the paper profile has
    amp: true
    channels_last: true
    in_memory: true
    decode_all: true
    slim_best: true
    keep_last: false
    log_every: 1
  ss: {epochs: 1, max_steps_per_epoch: 2, max_val_batches: 1, batch_size: 2, optimizer: adamw, lr: 1.0e-3, image_size: 256, workers: 0}
  tl: {epochs: 1, max_steps_per_epoch: 2, max_val_batches: 1, batch_size: 2, optimizer: adamw, lr: 1.0e-3, image_size: 256, workers: 0}
  encoder: {epochs: 1, max_steps_per_epoch: 2, max_val_batches: 1, batch_size: 2, optimizer: adamw, lr: 1.0e-3, workers: 0}
