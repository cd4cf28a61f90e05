#pragma once
// The Evaluation tab (issue 8, "Evaluation in the GUI"): the measures of `uscal evaluate` on
// files the user chooses (and, as one of the calibrations, the session's own): calibration
// precision and operator variability over several calibrations (Prager 1998, Table 4; Yaniv 2011),
// reconstruction precision of a point seen from many views (Table 5), reconstruction
// accuracy on known distances (Table 6), validation against an independent set. The inputs
// fill the same EvaluationOptions as the CLI's flags; the evaluation runs off the GUI thread
// with progress; the panel shows the report's summary table, its text and its histograms,
// and exports its HTML. All numbers come from the core's EvaluationReport.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QWidget>

#include "ui/evaluation_controller.h"
#include "ui/session_controller.h"

namespace uscal::ui {

class EvaluationPanel : public QWidget {
  Q_OBJECT
 public:
  EvaluationPanel(EvaluationController* controller, SessionController* session,
                  QWidget* parent = nullptr);

  // The inputs, as the user would set them.
  void SetMeasure(EvaluationMeasure measure);
  void SetCalibrationFiles(const QStringList& paths);
  void SetIncludeSessionCalibration(bool include);
  void SetPointsFile(const QString& path);
  void SetDistancesFile(const QString& path);
  void SetValidationPoint(const Eigen::Vector3d& point_in_phantom);
  // What the buttons do.
  bool Evaluate();
  bool ExportHtml(const QString& path);

  EvaluationOptions Options() const;
  int histogram_count() const;

 private:
  QWidget* BuildInputs();
  QWidget* BuildResults();
  // A file field and its "Choose..." button in one row; the field is returned in *field.
  QWidget* FileRow(QLineEdit** field, const char* name, const QString& placeholder,
                   const QString& filter);
  void AddCalibrationFiles(const QStringList& paths);
  void ShowInputsFor(EvaluationMeasure measure);
  void ShowSessionCalibration();
  void ShowError(const QString& message);  // empty: hidden
  void ShowState();
  void ShowReport();

  EvaluationController* controller_;
  SessionController* session_;
  QFormLayout* form_ = nullptr;
  QComboBox* measure_ = nullptr;
  QListWidget* calibrations_ = nullptr;
  QCheckBox* include_session_ = nullptr;
  QSpinBox* corner_u_ = nullptr;
  QSpinBox* corner_v_ = nullptr;
  QWidget* corner_row_ = nullptr;
  QLineEdit* points_ = nullptr;
  QLineEdit* distances_ = nullptr;
  QComboBox* target_kind_ = nullptr;
  QWidget* target_row_ = nullptr;
  QDoubleSpinBox* target_[3] = {};
  QLineEdit* phantom_def_ = nullptr;
  QWidget* plane_row_ = nullptr;
  QDoubleSpinBox* plane_[4] = {};
  QPushButton* run_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* export_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* summary_ = nullptr;
  QTableWidget* table_ = nullptr;
  QWidget* charts_ = nullptr;
  QVBoxLayout* charts_layout_ = nullptr;
  QPlainTextEdit* full_report_ = nullptr;
};

}  // namespace uscal::ui
