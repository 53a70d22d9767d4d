#pragma once

#include <Eigen/Core>
#include <QByteArray>
#include <QString>
#include <array>
#include <optional>
#include <variant>
#include <vector>

#include "turmell/kinematics/AnkleModel.h"

// Captured platform poses, the input of every axis estimate. Points are the platform vertices
// A, B, C (and their centroid PM) in the device base frame, mm; the sagittal plane is y = 0 of
// that frame.
namespace turmell::analysis {

// Which movement a sample belongs to. Neutral samples define θ1 = θ2 = 0; flexion (dorsi/plantar
// flexion) is dominated by the talocrural axis, inversion (inversion/eversion) by the subtalar.
enum class Trial { Neutral, Flexion, Inversion };

// "neutral", "flexion", "inversion".
QString trialName(Trial trial);
std::optional<Trial> parseTrialName(const QString& name);

struct LabelledPose {
  Trial trial = Trial::Neutral;
  kinematics::PlatformPoints points;  // A, B, C, PM in the base frame, mm
  // Optional square-root information of the nine coordinates (A, B, C stacked), 1/mm. Empty
  // means isotropic noise of unknown σ (every coordinate weighted alike).
  std::optional<Eigen::Matrix<double, 9, 9>> sqrtInformation;
  int sourceLine = 0;  // line of the input file, 0 when not read from a file
  // A sample re-expressed in the base frame of its trial's start after the base slipped on the
  // shank (device/SlipReframe.h): the base gyro gives the slip's rotation, not its translation,
  // so the vertices are known up to offsetScale · s, s one unknown 3-vector (base frame, mm) per
  // offsetGroup that the PoE fit estimates with the axes. −1: a sample in the base frame as is.
  int offsetGroup = -1;
  double offsetScale = 0.0;
};

// A pose with PM set to the centroid of A, B, C.
LabelledPose makePose(Trial trial, const Eigen::Vector3d& A, const Eigen::Vector3d& B,
                      const Eigen::Vector3d& C);

// Minimum number of samples a trial needs for a fit.
int minimumSamples(Trial trial);

// Parses CSV with columns trial,A_x,A_y,A_z,B_x,B_y,B_z,C_x,C_y,C_z and optionally
// offset_group,offset_scale (LabelledPose; −1 or empty: none) (header line optional, blank
// lines and lines starting with '#' ignored). Returns the poses or a one-line message naming
// the line (malformed row, unknown trial, non-finite number) or the trial with too few samples.
std::variant<std::vector<LabelledPose>, QString> parsePosesCsv(const QByteArray& csv);

// Reads and parses a file; the message names the file when it cannot be read.
std::variant<std::vector<LabelledPose>, QString> loadPosesCsv(const QString& path);

// CSV text in the format parsePosesCsv reads, with a header line; numbers to full precision; the
// offset columns only when a pose has an offset group.
QByteArray posesToCsv(const std::vector<LabelledPose>& poses);

// Counts per trial: {neutral, flexion, inversion}.
std::array<int, 3> countByTrial(const std::vector<LabelledPose>& poses);

}  // namespace turmell::analysis
