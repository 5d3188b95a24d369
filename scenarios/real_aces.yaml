# Three log robots on the ACES building log (UT Austin, Radish; see
# ../shared/logs/PROVENANCE.md): each replays its own stretch of the one recording, starting
# at another place and time, so that the merger must find how their maps fit together with
# no initial guess. The log is read from the data directory (MRSLAM_DATA_DIR, default
# ../shared beside the source tree); it is never committed. `mrslam run
# scenarios/real_aces.yaml` ends on its own once every stretch has been played.
name: real_aces
robots:
  # The north and east corridors, from the start.
  - {name: Jade, log: data:logs/aces-corrected.log.gz, from: 0, to: 450}
  # The south and west corridors back to the north one, from the south-east, 20 s later.
  - {name: Luna, log: data:logs/aces-corrected.log.gz, from: 300, to: 760, start_delay: 20}
  # The middle corridor, 40 s after Jade.
  - {name: Mars, log: data:logs/aces-corrected.log.gz, from: 840, to: 1100, start_delay: 40}
time_limit: 900   # simulated seconds; the stretches end by 500 s
seed: 1
logplay: {settle_time: 20}   # s after the last scan, for the last maps to merge
