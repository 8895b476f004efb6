// The images of the open folder as a list model (name, state, points) and the filter over it.
#pragma once

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

namespace fj::ui::labelling {

class LabelDocument;

class ImageListModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { NameColumn, PointsColumn, ColumnCount };
  enum Role { StatusRole = Qt::UserRole + 1, FlaggedRole };

  explicit ImageListModel(LabelDocument* doc, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role) const override;
  QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

  void refreshAll();
  void refreshRow(int row);

 private:
  LabelDocument* doc_;
};

// Filters by state and by a text in the file name, subject code or notes.
class ImageFilterModel : public QSortFilterProxyModel {
  Q_OBJECT

 public:
  enum class Filter { All, Unfinished, NotStarted, Partial, Done, Flagged };

  ImageFilterModel(LabelDocument* doc, QObject* parent = nullptr);
  void setFilter(Filter f);
  Filter filter() const { return filter_; }
  void setText(const QString& text);
  // The row on screen stays listed while it is being labelled, even when it stops matching.
  void setPinnedRow(int source_row);

 protected:
  bool filterAcceptsRow(int source_row, const QModelIndex& source_parent) const override;

 private:
  LabelDocument* doc_;
  Filter filter_ = Filter::All;
  QString text_;
  int pinned_ = -1;
};

}  // namespace fj::ui::labelling
