#ifndef MRSLAM_LAUNCHER_PROCESS_SECTIONS_H_
#define MRSLAM_LAUNCHER_PROCESS_SECTIONS_H_

#include "sim/scenario/scenario.h"

namespace mrslam::launcher {

// Reads the sections that the processes own (slam, merge, nav, decide, render) with the very
// readers those processes use, so that a typo in any of them exits 2 before anything starts
// instead of leaving one process dead in a running team. Throws InputError naming the file
// and key.
void CheckProcessSections(const sim::Scenario& scenario);

}  // namespace mrslam::launcher

#endif  // MRSLAM_LAUNCHER_PROCESS_SECTIONS_H_
