# What ARTiS believes about one camera frame (artis::online::Estimate).
# header.stamp: the input image's stamp; header.frame_id: the image's frame.
Header header
# Observation frame index (images received - 1, after drops).
int32 frame
# Matched reference frame (-1: warming up / no match).
int32 ref_frame
# Matcher score (fhdof/seqslam: lower is better; tpdf: higher is better; NaN without a match).
float32 score
# Confidence in [0, 1]; announced = a match with confidence >= min_confidence.
float32 confidence
bool announced
# Current action (after hysteresis): name and index in ~actions ("" / -1 before the first).
string action
int32 action_id
# Current reference segment (-1 before the first).
int32 segment
# Predicted next action ("" / -1 when none).
string next_action
int32 next_action_id
# Progress through the task in [0, 1].
float64 progress
# Observed speed (reference frames per nominal observation frame).
float64 speed
# Expected time until the next action starts (NaN before the first action).
float64 frames_to_next
float64 seconds_to_next
# Per action (index as in ~actions): probability of being the current action.
float32[] action_probabilities
# Fixed lag (~method track with ~track/fixed_lag L > 0): the step of the frame L frames back,
# smoothed over the L frames since. fixed_lag = L (0: no lagged output, also for the paper's
# methods); lagged_frame = frame - L (-1 for the first L frames and without a lag); the lagged
# action's name and index ("" / -1 before the first) and its smoothed probability (0 without).
# lagged_confidence: what a robot should act on, lagged_probability times the factor of this
# frame's confidence (the tracker's confidence mode, default agreement: the running agreement).
int32 fixed_lag
int32 lagged_frame
string lagged_action
int32 lagged_action_id
float64 lagged_probability
float64 lagged_confidence
# Time from receiving the image to this estimate (ms).
float64 latency_ms
