# The tracker's live tracks after one step of scans, in order of id; header.stamp is that
# step's stamp (the estimates' time). The counts are the planner's diagnostics, since its start.
Header header
Track[] tracks
uint32 steps                       # steps of scans fused
uint32 scans                       # scans fused
uint32 late_scans                  # dropped: their step had been fused already (docs/ros.md)
uint32 malformed_scans             # dropped: unknown robot or kind, non-finite or mis-sized values
