#pragma once

#include "turmell/acquisition/Pipeline.h"
#include "turmell/storage/Records.h"

// One sample of the data path as the capture writer stores it. Base frame, mm; accelerations in
// m/s² (the device reports g), angular rates in degrees per second.
namespace turmell::session {

struct SampleRecords {
  storage::RawSample raw;
  storage::PoseRecord pose;
};

// The raw sample (counts, IMUs, the frame's wire bytes if the pipeline kept them) and the pose
// record (vertices A, B, C; status; RMS residual) of `sample`. The pose status is Ok when the
// pose was solved, OutOfRange when a wire length was outside its sensor's range, Degenerate when
// the analytic solver's sphere centres were (nearly) collinear, NoSolution for every other
// failure; the RMS residual is the pipeline's fit_mm, and none for an unsolved pose.
SampleRecords toRecords(const acquisition::Sample& sample);

}  // namespace turmell::session
