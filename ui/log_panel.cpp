#include "ui/log_panel.h"

#include <QMetaObject>

namespace uscal::ui {

LogPanel::LogPanel(QWidget* parent) : QPlainTextEdit(parent) {
  setObjectName("logPanel");
  setReadOnly(true);
  setMaximumBlockCount(5000);
  // The sink runs with the log's lock held, possibly on a worker: it only queues the line.
  // The destructor swaps the sink back under that lock, so `this` is alive while it runs;
  // a queued call addressed to a destroyed panel is dropped by Qt.
  previous_ = SetLogSink([this](LogLevel level, const std::string& line) {
    QMetaObject::invokeMethod(
        this, [this, level, text = QString::fromStdString(line)] { Append(level, text); },
        Qt::QueuedConnection);
  });
}

LogPanel::~LogPanel() { SetLogSink(std::move(previous_)); }

void LogPanel::Append(LogLevel level, const QString& line) {
  appendPlainText(QString("%1: %2").arg(LogLevelName(level), line));
}

}  // namespace uscal::ui
