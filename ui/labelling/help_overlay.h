// The keyboard help drawn over the canvas (F1 or ?): every shortcut, taken from the actions
// themselves so it cannot drift from them, and the mouse gestures.
#pragma once

#include <QList>
#include <QString>
#include <QWidget>
#include <utility>

class QAction;

namespace fj::ui::labelling {

class HelpOverlay : public QWidget {
  Q_OBJECT

 public:
  struct Section {
    QString title;
    QList<std::pair<QString, QString>> rows;  // keys, what they do
  };

  explicit HelpOverlay(QWidget* parent);
  void setSections(const QList<Section>& sections);
  // A section from actions: each one's shortcuts (native text) and its text without '&'.
  static Section fromActions(const QString& title, const QList<QAction*>& actions);

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  QList<Section> sections_;
};

}  // namespace fj::ui::labelling
