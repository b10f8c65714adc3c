# As derail::ChannelCheck: what a channel of a two-channel pair says about one tick (CAN
# 0x240..0x242 channel A, 0x244..0x246 channel B). One topic per channel.

uint32 tick  # the tick's number since start
uint16 input_count  # inputs the tick consumed (samples and refused messages)
uint16 previous_input_count  # inputs the tick before it consumed
uint32 inputs_digest  # of every input consumed since start, in order
uint32 report_hash  # of the tick's decision
uint32 state_hash  # of the model's state after the tick
