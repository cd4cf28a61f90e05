#include "ui/export_panel.h"

#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QVBoxLayout>

namespace uscal::ui {

ExportPanel::ExportPanel(SessionController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  format_ = new QComboBox(this);
  format_->setObjectName("exportFormat");
  format_->addItem("IGSTK precomputed_transform XML (.xml)",
                   static_cast<int>(CalibrationFileFormat::kIgstkXml));
  format_->addItem("PLUS <Transform> for a device set (.xml)",
                   static_cast<int>(CalibrationFileFormat::kPlusTransform));
  format_->addItem("ITK transform for 3D Slicer (.tfm)", static_cast<int>(CalibrationFileFormat::kItkTfm));
  export_ = new QPushButton("Export...", this);
  export_->setObjectName("exportButton");
  import_ = new QPushButton("Import calibration...", this);
  import_->setObjectName("importButton");
  exported_ = new QLabel(this);
  exported_->setObjectName("exportedPath");
  exported_->setWordWrap(true);
  send_to_slicer_ = new SendToSlicerWidget(controller_, this);
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(export_);
  buttons->addWidget(import_);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(format_);
  layout->addLayout(buttons);
  layout->addWidget(exported_);
  layout->addWidget(send_to_slicer_);

  connect(export_, &QPushButton::clicked, this, [this] {
    const bool tfm = format_->currentData().toInt() == static_cast<int>(CalibrationFileFormat::kItkTfm);
    const QString path = QFileDialog::getSaveFileName(
        this, "Export the calibration", tfm ? "probe_from_image.tfm" : "probe_from_image.xml",
        tfm ? "ITK transform (*.tfm)" : "XML (*.xml)");
    if (!path.isEmpty()) ExportTo(path);
  });
  connect(import_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Import a calibration", {},
                                                      "Calibrations (*.xml *.tfm)");
    if (!path.isEmpty()) ImportFrom(path);
  });
  connect(controller_, &SessionController::stateChanged, this, &ExportPanel::ShowState);
  connect(controller_, &SessionController::documentChanged, this, &ExportPanel::ShowState);
  ShowState();
}

bool ExportPanel::ExportTo(const QString& path) {
  const auto format = static_cast<CalibrationFileFormat>(format_->currentData().toInt());
  return controller_->session().calibration().RequestExport(path.toStdString(), format);
}

bool ExportPanel::ImportFrom(const QString& path) {
  return controller_->session().calibration().RequestImportCalibration(path.toStdString());
}

void ExportPanel::ShowState() {
  export_->setEnabled(controller_->Accepts(SessionInput::kRequestExport));
  import_->setEnabled(controller_->Accepts(SessionInput::kRequestImportCalibration));
  const SessionDocument& d = controller_->session().document();
  QString text;
  if (d.result && !d.result->imported_from.empty()) {
    text = "Showing the calibration imported from " + QString::fromStdString(d.result->imported_from);
  }
  if (!d.exported_path.empty()) {
    if (!text.isEmpty()) text += "\n";
    text += "Last exported to " + QString::fromStdString(d.exported_path);
  }
  exported_->setText(text);
}

}  // namespace uscal::ui
