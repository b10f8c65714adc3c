# As derail::TrackInput: everything the monitor takes in, as one sample (CAN 0x110, 0x120, 0x121
# and 0x122). Each part carries its own validity; every value must lie within its CAN signal's
# DBC range even when its part is not valid.

uint32 sequence_number  # +1 per sample written by the sender
int64 time_ns  # sender's CLOCK_MONOTONIC (or virtual) time of the measurement

float64 speed_kmh  # >= 0
float64 accel_mps2  # positive = speeding up
bool speed_valid

float64 curvature_per_m  # positive = left-hand curve, 0 = straight
float64 cant_mm  # raise of the outer rail
bool geometry_valid

float64 preview_distance_m  # to the start of the next geometry
float64 preview_curvature_per_m
float64 preview_cant_mm
bool preview_valid  # false = no preview known

uint8 quality_class  # 0 ideal, 1 german-low, 2 german-high, 16..31 a measured class
bool quality_valid  # false = no class known
