#pragma once
// Step 4: write the calibration (IGSTK precomputed_transform XML, PLUS <Transform>, ITK
// .tfm or .h5 in a Slicer scene convention; docs/formats.md 1.2-1.4), or read one back to view
// it against the session's data, or send it to 3D Slicer live over OpenIGTLink
// (ui/send_to_slicer_widget.h). Enabled from the session's state.
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QWidget>

#include "ui/send_to_slicer_widget.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class ExportPanel : public QWidget {
  Q_OBJECT
 public:
  ExportPanel(SessionController* controller, QWidget* parent = nullptr);

  bool ExportTo(const QString& path);
  bool ImportFrom(const QString& path);
  SendToSlicerWidget* send_to_slicer() const { return send_to_slicer_; }

 private:
  void ShowState();

  SessionController* controller_;
  QComboBox* format_;
  QComboBox* scene_;
  QPushButton* export_;
  QPushButton* import_;
  QLabel* exported_;
  SendToSlicerWidget* send_to_slicer_;
};

}  // namespace uscal::ui
