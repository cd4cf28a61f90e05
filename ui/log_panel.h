#pragma once
// The process log (core/util/log.h) in a panel: every state transition, rejected request
// and warning, so a user can see what happened and a session can be replayed. Lines may be
// logged from worker threads; they reach the panel through queued calls.
#include <QPlainTextEdit>

#include "core/util/log.h"

namespace uscal::ui {

class LogPanel : public QPlainTextEdit {
  Q_OBJECT
 public:
  explicit LogPanel(QWidget* parent = nullptr);
  ~LogPanel() override;  // gives the log its previous sink back

 private:
  void Append(LogLevel level, const QString& line);
  LogSink previous_;
};

}  // namespace uscal::ui
