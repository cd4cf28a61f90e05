#include "ui/session_menu.h"

#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>

#include "ui/recent_sessions.h"

namespace uscal::ui {

SessionKeeper::Outcome OpenSessionAsking(SessionKeeper* keeper, const QString& path,
                                         WhenLocked when_locked, QWidget* dialog_parent) {
  const SessionKeeper::Outcome outcome = keeper->Open(path, SessionAccess::kReadWrite);
  if (outcome != SessionKeeper::Outcome::kLocked) return outcome;
  if (when_locked == WhenLocked::kAsk) {
    QMessageBox question(QMessageBox::Warning, "Session in use",
                         QString("%1 is open in %2.\n\nTwo windows writing one session would "
                                 "overwrite each other's work. You can look at it read-only "
                                 "(nothing is saved; Session > Save as keeps your changes in "
                                 "another file).").arg(path, SessionKeeper::LockHolder(path)),
                         QMessageBox::Cancel, dialog_parent);
    question.setObjectName("sessionInUseQuestion");
    QPushButton* read_only = question.addButton("Open read-only", QMessageBox::AcceptRole);
    question.exec();
    if (question.clickedButton() != read_only) return SessionKeeper::Outcome::kLocked;
  }
  return keeper->Open(path, SessionAccess::kReadOnly);
}

SessionMenu::SessionMenu(SessionKeeper* keeper, QWidget* parent)
    : QMenu("&Session", parent), keeper_(keeper) {
  setObjectName("sessionMenu");
  QAction* open = addAction("&Open session...", this, [this, parent] {
    const QString path = QFileDialog::getOpenFileName(parent, "Open a session", {},
                                                      "uscal sessions (*.json)");
    if (!path.isEmpty()) OpenSessionAsking(keeper_, path, WhenLocked::kAsk, parent);
  });
  open->setShortcut(QKeySequence::Open);
  recent_ = addMenu("Open &recent");
  recent_->setObjectName("recentSessionsMenu");
  connect(recent_, &QMenu::aboutToShow, this, &SessionMenu::FillRecent);
  FillRecent();
  QAction* save_as = addAction("Save &as...", this, [this, parent] {
    const QString path = QFileDialog::getSaveFileName(parent, "Autosave the session into", {},
                                                      "uscal sessions (*.json)");
    if (path.isEmpty() || keeper_->SaveAs(path)) return;
    QMessageBox::warning(parent, "Session in use",
                         QString("%1 is open in %2: choose another file.")
                             .arg(path, SessionKeeper::LockHolder(path)));
  });
  save_as->setShortcut(QKeySequence::SaveAs);
}

void SessionMenu::FillRecent() {
  recent_->clear();
  const QStringList recent = RecentSessions();
  for (const QString& path : recent) {
    QAction* action = recent_->addAction(QFileInfo(path).fileName(), this, [this, path] {
      OpenSessionAsking(keeper_, path, WhenLocked::kAsk, parentWidget());
    });
    action->setToolTip(path);
    action->setStatusTip(path);
  }
  recent_->setEnabled(!recent.isEmpty());
}

}  // namespace uscal::ui
