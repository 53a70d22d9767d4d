#include "turmell/report/ReportLanguage.h"

#include <QDateTime>
#include <QTranslator>
#include <cmath>

#include "ReportLog.h"
#include "turmell/io/InstalledData.h"

namespace turmell::report {

std::optional<Language> parseLanguage(const QString& code) {
  if (code == QLatin1String("en")) return Language::English;
  if (code == QLatin1String("es")) return Language::Spanish;
  return std::nullopt;
}

QString languageCode(Language language) {
  return language == Language::Spanish ? QStringLiteral("es") : QStringLiteral("en");
}

QString translationFile(Language language) {
  if (language == Language::English) return {};
  const QString file =
      io::locateInstalledData(QStringLiteral("translations/turmell_es.qm"), /*xdg=*/false);
  return file.isEmpty() ? QStringLiteral(":/i18n/turmell_es.qm") : file;
}

ReportText::ReportText(Language language)
    : m_language(language),
      m_locale(language == Language::Spanish ? QLocale(QLocale::Spanish, QLocale::Spain)
                                             : QLocale(QLocale::English, QLocale::UnitedKingdom)) {
  m_locale.setNumberOptions(QLocale::OmitGroupSeparator);
  if (language == Language::Spanish) {
    auto translator = std::make_shared<QTranslator>();
    if (translator->load(translationFile(language)))
      m_translator = std::move(translator);
    else
      qCWarning(lcReport) << "the Spanish translation is missing from this build";
  }
}

QString ReportText::operator()(const char* source) const {
  if (m_translator) {
    const QString t = m_translator->translate("Report", source);
    if (!t.isEmpty()) return t;
  }
  return QString::fromUtf8(source);
}

QString ReportText::number(double value, int decimals) const {
  // No "-0.0": a value that rounds to zero is shown as zero.
  const double scale = std::pow(10.0, decimals);
  if (std::round(value * scale) == 0.0) value = 0.0;
  return m_locale.toString(value, 'f', decimals);
}

QString ReportText::vector(double x, double y, double z, int decimals) const {
  const QString sep = m_language == Language::Spanish ? QStringLiteral("; ") : QStringLiteral(", ");
  return QStringLiteral("(%1%4%2%4%3)")
      .arg(number(x, decimals), number(y, decimals), number(z, decimals), sep);
}

QString ReportText::date(const QDate& d) const {
  return d.isValid() ? d.toString(Qt::ISODate) : QStringLiteral("—");
}

QString ReportText::dateTime(const QDateTime& t) const {
  return t.isValid() ? t.toLocalTime().toString(QStringLiteral("yyyy-MM-dd HH:mm t"))
                     : QStringLiteral("—");
}

}  // namespace turmell::report
