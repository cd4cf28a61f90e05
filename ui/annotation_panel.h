#pragma once
// Step 2 for point-target phantoms (issue 8): progress (annotated / skipped / left), the wire
// picker of wire phantoms (the wire of the frame range starting at the current frame,
// remembered from frame to frame), buttons for the annotation keys, export and import of
// the tracked points CSV (formats.md 2.1), the running calibration's state, the keys, and
// the suggestions' detector (dot size, least score, roundness: tuned on the frames shown).
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>
#include <vector>

#include "ui/annotation_workspace.h"
#include "ui/job_progress_bar.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class AnnotationPanel : public QWidget {
  Q_OBJECT
 public:
  AnnotationPanel(SessionController* controller, AnnotationWorkspace* workspace,
                  QWidget* parent = nullptr);

  // The buttons' actions without their file dialogs (for scripts and tests).
  bool ExportPointsTo(const QString& path);
  bool ImportPointsFrom(const QString& path);
  QString progress_text() const { return progress_->text(); }

 private:
  void Refresh();
  QPushButton* CommandButton(const QString& text, const QString& keys, const char* name,
                             AnnotationCommand command);
  QDoubleSpinBox* SuggestionBox(const char* name, double low, double high, int decimals,
                                const QString& tip);
  void RequestSuggestionOptions();

  SessionController* controller_;
  AnnotationWorkspace* workspace_;
  QLabel* progress_;
  QLabel* suggestions_;
  std::vector<QWidget*> suggestion_row_widgets_;  // the suggestions' detector, tunable
  // N-wire recordings: the automatic segmentation's progress or summary, and its cancel.
  JobProgressBar* segmentation_;
  QLabel* segmentation_summary_;
  QPushButton* cancel_segmentation_;
  QLabel* wire_label_;
  QComboBox* wire_;
  std::vector<QPushButton*> command_buttons_;
  QPushButton* export_;
  QPushButton* import_;
  QLabel* running_;
  QDoubleSpinBox* suggestion_sigma_;
  QDoubleSpinBox* suggestion_score_;
  QDoubleSpinBox* suggestion_roundness_;
};

}  // namespace uscal::ui
