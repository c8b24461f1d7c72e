# handdrive_synth: synthetic driver videos with exact per-frame ground truth.
