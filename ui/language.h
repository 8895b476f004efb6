// Languages of the user interface. The operator's language is application-wide (translators
// installed in QCoreApplication, widgets retranslate on QEvent::LanguageChange); the patient
// window may use another one through a PatientLanguage of its own. Translations are the
// fingerjoint_<code>.qm files embedded under :/i18n (see translations/).
#pragma once

#include <QCoreApplication>
#include <QList>
#include <QString>
#include <QTranslator>
#include <memory>

namespace fj::ui {

struct LanguageInfo {
  QString code;  // "en", "da", "de"
  QString name;  // in the language itself: "English", "Dansk", "Deutsch"
};

// English (the source language) first, then every embedded translation, by code.
QList<LanguageInfo> availableLanguages();

// The language code a setting means: empty (or unknown) follows the system locale, which falls
// back to English when no translation matches it.
QString resolveLanguage(const QString& code);

// Replaces the application's translators (FingerJoint's and Qt's own for standard dialogs) by
// those of `code` (empty: the system locale) and thereby sends QEvent::LanguageChange to every
// widget. Returns the language now in use.
QString setApplicationLanguage(const QString& code);
// The language set by the last setApplicationLanguage() ("en" before any).
QString applicationLanguage();

// The patient window's own language: empty follows the application, any code its own
// translator (English: the source texts).
class PatientLanguage {
 public:
  PatientLanguage();
  ~PatientLanguage();
  // Returns false (and falls back to English) when no translation for `code` is embedded.
  bool setLanguage(const QString& code);
  QString language() const { return code_; }
  // The language actually shown ("en", "da", ...), resolving "follow the application".
  QString effectiveLanguage() const;
  // Like QCoreApplication::translate, with this language instead of the application's.
  QString translate(const char* context, const char* source, int n = -1) const;

 private:
  QString code_;
  std::unique_ptr<QTranslator> translator_;
};

}  // namespace fj::ui
