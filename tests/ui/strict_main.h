// QTEST_MAIN with a message handler that makes the test fail on any unexpected Qt warning
// (the platform plugin's notes about what the offscreen platform cannot do are expected).
#pragma once

#include <QtTest>

#include <cstdio>
#include <mutex>

namespace fj::test {

inline QStringList& unexpectedMessages() {
  static QStringList list;
  return list;
}

inline void strictHandler(QtMsgType type, const QMessageLogContext& context,
                          const QString& message) {
  static std::mutex mutex;
  static const QStringList expected = {
      QStringLiteral("This plugin does not support"),  // offscreen: raise(), propagateSizeHints()
      QStringLiteral("XDG_RUNTIME_DIR not set"),       // headless machines
      QStringLiteral("QTextToSpeech"),                 // no speech engine on CI machines
  };
  if (type == QtWarningMsg || type == QtCriticalMsg || type == QtFatalMsg) {
    bool known = false;
    for (const QString& e : expected) known = known || message.contains(e);
    if (!known) {
      std::lock_guard lock(mutex);
      unexpectedMessages() << message;
    }
  }
  const QByteArray text = qFormatLogMessage(type, context, message).toLocal8Bit();
  std::fprintf(stderr, "%s\n", text.constData());
}

}  // namespace fj::test

#define FJ_QTEST_MAIN(TestObject)                                                 \
  int main(int argc, char** argv) {                                               \
    qInstallMessageHandler(fj::test::strictHandler);                              \
    QApplication app(argc, argv);                                                 \
    app.setAttribute(Qt::AA_Use96Dpi, true);                                      \
    TestObject tc;                                                                \
    const int failed = QTest::qExec(&tc, argc, argv);                             \
    if (!fj::test::unexpectedMessages().isEmpty()) {                              \
      std::fprintf(stderr, "FAIL: %lld unexpected warning(s), first: %s\n",       \
                   static_cast<long long>(fj::test::unexpectedMessages().size()), \
                   qPrintable(fj::test::unexpectedMessages().first()));           \
      return failed + 1;                                                          \
    }                                                                             \
    return failed;                                                                \
  }
