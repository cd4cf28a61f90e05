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
  format_->addItem("ITK transform for 3D Slicer, HDF5 (.h5)",
                   static_cast<int>(CalibrationFileFormat::kItkH5));
  // docs/formats-conventions.md, "Transforms for 3D Slicer".
  scene_ = new QComboBox(this);
  scene_->setObjectName("exportSlicerScene");
  scene_->addItem("Slicer scene: SlicerIGT (node matrix = PLUS matrix)",
                  static_cast<int>(SlicerScene::kPlus));
  scene_->addItem("Slicer scene: volume reader (LPS/RAS converted)",
                  static_cast<int>(SlicerScene::kRas));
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
  layout->addWidget(scene_);
  layout->addLayout(buttons);
  layout->addWidget(exported_);
  layout->addWidget(send_to_slicer_);

  connect(export_, &QPushButton::clicked, this, [this] {
    const auto format = static_cast<CalibrationFileFormat>(format_->currentData().toInt());
    const bool tfm = format == CalibrationFileFormat::kItkTfm;
    const bool h5 = format == CalibrationFileFormat::kItkH5;
    const QString path = QFileDialog::getSaveFileName(this, "Export the calibration",
                                                      tfm  ? "probe_from_image.tfm"
                                                      : h5 ? "probe_from_image.h5"
                                                      : format == CalibrationFileFormat::kPlusConfiguration
                                                          ? "PlusDeviceSet.calibrated.xml"
                                                          : "probe_from_image.xml",
                                                      tfm  ? "ITK transform (*.tfm)"
                                                      : h5 ? "ITK transform, HDF5 (*.h5)"
                                                           : "XML (*.xml)");
    if (!path.isEmpty()) ExportTo(path);
  });
  connect(import_, &QPushButton::clicked, this, [this] {
    const QString path = QFileDialog::getOpenFileName(this, "Import a calibration", {},
                                                      "Calibrations (*.xml *.tfm *.txt *.h5)");
    if (!path.isEmpty()) ImportFrom(path);
  });
  connect(format_, &QComboBox::currentIndexChanged, this, &ExportPanel::ShowState);
  connect(controller_, &SessionController::stateChanged, this, &ExportPanel::ShowState);
  connect(controller_, &SessionController::documentChanged, this, &ExportPanel::ShowState);
  ShowState();
}

bool ExportPanel::ExportTo(const QString& path) {
  const auto format = static_cast<CalibrationFileFormat>(format_->currentData().toInt());
  const auto scene = static_cast<SlicerScene>(scene_->currentData().toInt());
  return controller_->session().calibration().RequestExport(path.toStdString(), format, scene);
}

bool ExportPanel::ImportFrom(const QString& path) {
  return controller_->session().calibration().RequestImportCalibration(path.toStdString());
}

void ExportPanel::ShowState() {
  // The device set with Image->Probe set is offered when the phantom came from one.
  const int device_set = format_->findData(static_cast<int>(CalibrationFileFormat::kPlusConfiguration));
  const bool has_device_set = !controller_->session().document().plus_configuration.empty();
  if (has_device_set && device_set < 0) {
    format_->addItem("PLUS device set with Image->Probe set (.xml)",
                     static_cast<int>(CalibrationFileFormat::kPlusConfiguration));
  } else if (!has_device_set && device_set >= 0) {
    format_->removeItem(device_set);
  }
  export_->setEnabled(controller_->Accepts(SessionInput::kRequestExport));
  import_->setEnabled(controller_->Accepts(SessionInput::kRequestImportCalibration));
  const auto format = static_cast<CalibrationFileFormat>(format_->currentData().toInt());
  scene_->setEnabled(format == CalibrationFileFormat::kItkTfm ||
                     format == CalibrationFileFormat::kItkH5);
  const SessionDocument& d = controller_->session().document();
  QString text;
  if (d.result && !d.result->imported_from.empty()) {
    text = "Showing the calibration imported from " + QString::fromStdString(d.result->imported_from);
    if (!d.result->straightening_warning.empty()) {
      text += "\nWarning: " + QString::fromStdString(d.result->straightening_warning);
    }
  }
  if (!d.exported_path.empty()) {
    if (!text.isEmpty()) text += "\n";
    text += "Last exported to " + QString::fromStdString(d.exported_path);
  }
  exported_->setText(text);
}

}  // namespace uscal::ui
