#pragma once
// Step 2 of the plane workflow (Prager 1998, Appendix): the ROI tools and the line detector's
// five parameters n, sigma, T, d and p, bound to the same LineDetectorOptions struct the CLI
// fills from --n --sigma --threshold --distance --fraction. Every edit is a request to the
// session; the image shows the detector's result on the current frame at once. "Another
// random frame" checks the parameters on frames chosen at random; "Detect all" runs the
// detector on every frame in the background, with progress and cancel.
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QWidget>

#include "ui/roi_editor.h"
#include "ui/job_progress_bar.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class LineDetectorPanel : public QWidget {
  Q_OBJECT
 public:
  LineDetectorPanel(SessionController* controller, QWidget* parent = nullptr);

  // The verdict of the detector on the frame shown (set by the main window's overlay).
  void SetPreviewVerdict(const QString& verdict);

 signals:
  void roiToolChosen(RoiTool tool);
  void resetRoiRequested();

 private:
  void ShowDocument();  // widgets from the document (after any change or a refused edit)
  void ShowState();     // enabled from session().Accepts(...)
  void SendOptions();   // widgets -> RequestSetDetectorOptions
  void ShowProgress(const QString& stage, qint64 done, qint64 total);

  SessionController* controller_;
  QPushButton* rectangle_;
  QPushButton* polygon_;
  QPushButton* sector_;
  QPushButton* reset_roi_;
  QSpinBox* n_;
  QDoubleSpinBox* sigma_;
  QDoubleSpinBox* threshold_;
  QDoubleSpinBox* distance_;
  QDoubleSpinBox* fraction_;
  QDoubleSpinBox* max_tilt_;
  QPushButton* random_frame_;
  QPushButton* detect_all_;
  QPushButton* cancel_;
  JobProgressBar* progress_;
  QLabel* verdict_;
  QLabel* summary_;
};

}  // namespace uscal::ui
