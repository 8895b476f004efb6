// The labelling tool's commands as QActions: text, shortcuts, tips and object names ("labelling.*"
// so that a host window or a test can find them). The widget connects each to its handler, adds
// them to itself (shortcut context: the labelling widget and its children) and groups them into
// menus a main window can show.
#pragma once

#include <QList>
#include <array>

class QAction;
class QObject;

namespace fj::ui::labelling {

struct LabellingActions {
  explicit LabellingActions(QObject* parent);

  // Labels file
  QAction* open_folder;
  QAction* open_labels;
  QAction* new_labels;
  QAction* save;
  QAction* save_as;
  QAction* import_coco;
  QAction* export_coco;
  QAction* export_csv;
  // Edit (undo and redo come from the undo stack)
  QAction* undo = nullptr;
  QAction* redo = nullptr;
  QAction* prefill;
  QAction* accept_suggestion;
  QAction* accept_all;
  QAction* clear_suggestions;
  QAction* auto_prefill;
  QAction* measure_width;
  QAction* flag;
  QAction* copy_previous;
  // Point
  QAction* next_point;
  QAction* prev_point;
  std::array<QAction*, 5> finger;  // 1..5: thumb..little
  QAction* joint_mcp;
  QAction* joint_pip;
  QAction* joint_dip;
  QAction* joint_tip;
  QAction* wrist;
  QAction* thumb_cmc;
  QAction* mark_visible;
  QAction* mark_estimated;
  QAction* mark_absent;
  QAction* delete_point;
  // Go
  QAction* prev_image;
  QAction* next_image;
  QAction* next_unfinished;
  QAction* prev_unfinished;
  QAction* find;
  // View
  QAction* zoom_in;
  QAction* zoom_out;
  QAction* fit;
  QAction* actual_size;
  QAction* magnifier;
  QAction* names;
  QAction* compare;
  QAction* reset_display;
  QAction* help;

  QList<QAction*> fileActions() const;
  QList<QAction*> editActions() const;  // nullptr entries are separators
  QList<QAction*> pointActions() const;
  QList<QAction*> goActions() const;
  QList<QAction*> viewActions() const;
  QList<QAction*> all() const;
};

}  // namespace fj::ui::labelling
