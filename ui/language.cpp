#include "language.h"

#include <QDir>
#include <QEvent>
#include <QFile>
#include <QLibraryInfo>
#include <QLocale>
#include <QPointer>
#include <QRegularExpression>

namespace fj::ui {
namespace {

constexpr char kQmDir[] = ":/i18n";
constexpr char kQmPrefix[] = "fingerjoint_";

QPointer<QTranslator> g_own;
QPointer<QTranslator> g_qt;
QString g_language = QStringLiteral("en");

bool hasTranslation(const QString& code) {
  return QFile::exists(
      QStringLiteral("%1/%2%3.qm").arg(QLatin1String(kQmDir), QLatin1String(kQmPrefix), code));
}

}  // namespace

QList<LanguageInfo> availableLanguages() {
  QList<LanguageInfo> list{{QStringLiteral("en"), QStringLiteral("English")}};
  const QStringList files =
      QDir(QLatin1String(kQmDir))
          .entryList({QLatin1String(kQmPrefix) + QStringLiteral("*.qm")}, QDir::Files, QDir::Name);
  for (const QString& f : files) {
    const QString code = f.mid(int(qstrlen(kQmPrefix))).chopped(3);
    QString name = QLocale(code).nativeLanguageName();
    if (!name.isEmpty()) name[0] = name[0].toUpper();  // "dansk" -> "Dansk"
    list.push_back({code, name.isEmpty() ? code : name});
  }
  return list;
}

QString resolveLanguage(const QString& code) {
  const QString c = code.trimmed().toLower();
  if (c == QLatin1String("en") || c.startsWith(QLatin1String("en_"))) return QStringLiteral("en");
  if (!c.isEmpty()) {
    const QString base = c.section(QRegularExpression(QStringLiteral("[_-]")), 0, 0);
    if (hasTranslation(base)) return base;
  }
  // The system's preferred languages in order ("da-DK", "da", "en-US", ...).
  for (const QString& ui : QLocale::system().uiLanguages()) {
    const QString base = ui.section(QLatin1Char('-'), 0, 0).toLower();
    if (base == QLatin1String("en")) return QStringLiteral("en");
    if (hasTranslation(base)) return base;
  }
  return QStringLiteral("en");
}

QString setApplicationLanguage(const QString& code) {
  const QString lang = resolveLanguage(code);
  if (g_own) {
    QCoreApplication::removeTranslator(g_own);
    delete g_own;
  }
  if (g_qt) {
    QCoreApplication::removeTranslator(g_qt);
    delete g_qt;
  }
  g_language = lang;
  if (lang != QLatin1String("en")) {
    auto* qt = new QTranslator(QCoreApplication::instance());
    if (qt->load(QLocale(lang), QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
      QCoreApplication::installTranslator(qt);
    g_qt = qt;
    auto* own = new QTranslator(QCoreApplication::instance());
    if (own->load(QStringLiteral("%1%2").arg(QLatin1String(kQmPrefix), lang),
                  QLatin1String(kQmDir)))
      QCoreApplication::installTranslator(own);
    g_own = own;
  }
  // (Un)installing sends this only while the event loop runs; the widgets must hear it always.
  QEvent change(QEvent::LanguageChange);
  QCoreApplication::sendEvent(QCoreApplication::instance(), &change);
  return lang;
}

QString applicationLanguage() {
  return g_language;
}

PatientLanguage::PatientLanguage() = default;
PatientLanguage::~PatientLanguage() = default;

bool PatientLanguage::setLanguage(const QString& code) {
  translator_.reset();
  code_ = code.trimmed().toLower();
  if (code_.isEmpty() || code_ == QLatin1String("en")) return true;
  auto t = std::make_unique<QTranslator>();
  if (!t->load(QStringLiteral("%1%2").arg(QLatin1String(kQmPrefix), code_),
               QLatin1String(kQmDir))) {
    code_ = QStringLiteral("en");
    return false;
  }
  translator_ = std::move(t);
  return true;
}

QString PatientLanguage::effectiveLanguage() const {
  return code_.isEmpty() ? applicationLanguage() : code_;
}

QString PatientLanguage::translate(const char* context, const char* source, int n) const {
  if (code_.isEmpty()) return QCoreApplication::translate(context, source, nullptr, n);
  QString text = translator_ ? translator_->translate(context, source, nullptr, n) : QString();
  if (text.isEmpty()) text = QString::fromUtf8(source);
  if (n >= 0) text.replace(QLatin1String("%n"), QString::number(n));
  return text;
}

}  // namespace fj::ui
