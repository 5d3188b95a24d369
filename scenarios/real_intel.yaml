# Three log robots on the Intel Research Lab log (Radish; see ../shared/logs/PROVENANCE.md):
# each replays its own stretch of the one recording, starting at another place and time, so
# that the merger must find how their maps fit together with no initial guess. The log is
# read from the data directory (MRSLAM_DATA_DIR, default ../shared beside the source tree);
# it is never committed. `mrslam run scenarios/real_intel.yaml` ends on its own once every
# stretch has been played.
name: real_intel
robots:
  # The first loop of the outer corridor, from the lab's start corner.
  - {name: Jade, log: data:logs/intel-corrected.log.gz, from: 0, to: 320}
  # The second loop, from the east corridor, 30 s later.
  - {name: Luna, log: data:logs/intel-corrected.log.gz, from: 396, to: 700, start_delay: 30}
  # The south and west corridors, much later in the recording, 60 s after Jade.
  - {name: Mars, log: data:logs/intel-corrected.log.gz, from: 1400, to: 1700, start_delay: 60}
time_limit: 600   # simulated seconds; the stretches end by 360 s
seed: 1
logplay: {settle_time: 20}   # s after the last scan, for the last maps to merge
