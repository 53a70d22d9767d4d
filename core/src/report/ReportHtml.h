#pragma once

#include <QString>
#include <QStringList>
#include <optional>

#include "turmell/analysis/ClinicalSummary.h"
#include "turmell/report/ReportDocument.h"
#include "turmell/report/ReportLanguage.h"
#include "turmell/storage/Records.h"

// The pieces of HTML (Qt's rich-text subset) and the wording every report page shares.
namespace turmell::report::html {

inline constexpr const char* kAccent = "#1f4e79";
inline constexpr const char* kLabel = "#55606a";
inline constexpr const char* kAlert = "#b03a2e";

QString esc(const QString& s);
QString heading(const QString& text);
// A small grey paragraph under a table or figure.
QString note(const QString& text);
// A table with thin rules between rows; `header` cells in the first row, `widths` in percent
// ("28,16,...").
QString tableStart(const QStringList& header, const QString& widths = {});
QString row(const QStringList& cells, bool firstIsLabel = true);
// A row spanning `columns` cells, as a group title inside a table.
QString groupRow(const QString& title, int columns);
QString pageBreak();

QString deg(const ReportText& t, std::optional<double> v, int decimals = 1);
QString mm(const ReportText& t, std::optional<double> v, int decimals = 1);
QString pm(const QString& s);  // "± s", or "—"
// "12.3° ± 0.4°", "12.3° ± —" or "—"; `signedValue` writes "+" before a positive value.
QString valueCell(const ReportText& t, const analysis::ClinicalValue& v, bool signedValue = false);

QString sideName(const ReportText& t, storage::Side s);       // "right ankle"
QString kindName(const ReportText& t, storage::TrialKind k);  // "flexion"
// The clinical name of a quantity ("Dorsiflexion", "TC axis angle to the shank axis", ...) and a
// short one for the charts ("TC to shank").
QString quantityName(const ReportText& t, analysis::ClinicalQuantity q);
QString quantityShortName(const ReportText& t, analysis::ClinicalQuantity q);

// The header every report opens with: logo, clinic, title and subtitle; a date on the right,
// and the accent rule under it.
QString documentHeader(const ReportOptions& options, const QString& title, const QString& subtitle,
                       const QString& dateLabel, const QString& date);

}  // namespace turmell::report::html
