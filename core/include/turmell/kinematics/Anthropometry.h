#pragma once

#include <QByteArray>
#include <QString>
#include <variant>

// Anthropometric parameters of the two-axis ankle model (paper §2.1, Table 1, Listing 1).
// Lengths in mm, angles in degrees.
namespace turmell::kinematics {

struct Anthropometry {
  double height_mm = 1750.0;  // H, body height
  double Q_mm = 5.0;          // distance r1–r2 in the sagittal plane (eq. 2)
  double R = 0.54;            // W/w, proportion of the malleolar segment (eq. 7)
  // K, L: from the most lateral point to the lateral end of the TC segment; O, P: from the most
  // medial point to its medial end. The paper names those ends M2, M1 in eq. 6 and M1, M2 in
  // eqs. 42–43; the code follows eqs. 42–43: M1 = MLP − [L, 0, K], M2 = MMP − [−P, 0, O].
  double K_mm = 12.0;  // MLP to M1, vertical (eq. 42)
  double L_mm = 11.0;  // MLP to M1, horizontal (eq. 42)
  double O_mm = 16.0;  // MMP to M2, vertical (eq. 43)
  double P_mm = 1.0;   // MMP to M2, horizontal (eq. 43)
  // TC direction: ẑ rotated by tc_about_x_deg about x, then tc_about_z_deg about z (Listing 1).
  double tc_about_x_deg = 80.0;
  double tc_about_z_deg = -6.0;
  // ST direction: x̂ rotated by st_about_y_deg about y, then st_about_z_deg about z (Listing 1).
  double st_about_y_deg = 41.0;
  double st_about_z_deg = 23.0;

  // Empty when every value is usable, else a message naming the offending field.
  QString validate() const;
};

// Parses a JSON object holding any of height_mm, Q_mm, R, K_mm, L_mm, O_mm, P_mm,
// tc_about_x_deg, tc_about_z_deg, st_about_y_deg, st_about_z_deg; missing keys keep the
// defaults. Returns the parameters or a one-line message naming the problem (malformed JSON,
// unknown key, a value that is not a finite number, a value out of range).
std::variant<Anthropometry, QString> parseAnthropometry(const QByteArray& json);

// Reads and parses a file; the message names the file when it cannot be read.
std::variant<Anthropometry, QString> loadAnthropometry(const QString& path);

}  // namespace turmell::kinematics
