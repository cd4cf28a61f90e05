#include "ui/session_keeper.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <utility>

#include "core/session/session_file.h"
#include "core/util/errors.h"
#include "ui/recent_sessions.h"

namespace uscal::ui {

namespace {

QString LockPath(const QString& path) { return path + ".lock"; }

std::unique_ptr<QLockFile> NewLock(const QString& path) {
  auto lock = std::make_unique<QLockFile>(LockPath(path));
  // Never stale by age: a session is open for hours. A lock whose process is gone (a crash,
  // a kill) is stale whatever its age, and QLockFile takes it over.
  lock->setStaleLockTime(0);
  return lock;
}

// Work that took a user's time: a session with only a data source can be made again.
bool WorthKeeping(const QString& path) {
  if (!QFileInfo::exists(path)) return false;
  try {
    const SessionDocument document = ReadSessionFile(path.toStdString());
    return !document.annotations.empty() || !document.lines.empty() || document.result;
  } catch (const InputError&) {
    return QFileInfo(path).size() > 0;  // unreadable here; the user may still want it
  }
}

}  // namespace

SessionKeeper::SessionKeeper(SessionController* controller, QObject* parent)
    : QObject(parent), controller_(controller) {
  connect(controller_, &SessionController::stateChanged, this, &SessionKeeper::OnStateChanged);
}

QString SessionKeeper::LockHolder(const QString& path) {
  const std::unique_ptr<QLockFile> lock = NewLock(path);
  if (lock->tryLock(0)) return {};
  qint64 pid = 0;
  QString host, application;
  if (!lock->getLockInfo(&pid, &host, &application)) return "another program";
  return QString("%1 (process %2 on %3)").arg(application.isEmpty() ? "uscal-studio" : application)
      .arg(pid).arg(host);
}

bool SessionKeeper::TakeLock(const QString& path) {
  std::unique_ptr<QLockFile> lock = NewLock(path);
  QDir().mkpath(QFileInfo(path).absolutePath());
  if (!lock->tryLock(0)) return false;
  lock_ = std::move(lock);
  return true;
}

SessionKeeper::Outcome SessionKeeper::Open(const QString& path, SessionAccess access) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  CalibrationSessionComponent& session = controller_->session();
  if (!session.Accepts(SessionInput::kRequestOpenSession)) {
    session.RequestOpenSession(absolute.toStdString());  // refused, with the reason in words
    return Outcome::kRefused;
  }
  std::unique_ptr<QLockFile> previous_lock = std::move(lock_);
  if (access == SessionAccess::kReadWrite && !TakeLock(absolute)) {
    lock_ = std::move(previous_lock);
    return Outcome::kLocked;
  }
  session.SetAutosavePath({});  // on again once the restored data is loaded
  path_ = absolute;
  access_ = access;
  holding_writes_ = false;
  previous_lock.reset();
  emit sessionChanged(path_, read_only());
  if (!QFileInfo::exists(path_)) return Outcome::kStarted;
  RememberSession(path_);
  restoring_ = true;
  const bool accepted = session.RequestOpenSession(path_.toStdString());
  restoring_ = false;
  if (accepted) {
    pending_message_ = QString("Session %1 restored; every change is saved into it.").arg(path_);
  } else {
    emit message(QString("%1 is kept as it is: it is written again only after new data is "
                         "loaded, and then a copy of it is kept first.").arg(path_));
  }
  return Outcome::kRestored;
}

bool SessionKeeper::SaveAs(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  if (absolute == path_ && !read_only()) return true;
  std::unique_ptr<QLockFile> previous_lock = std::move(lock_);
  if (!TakeLock(absolute)) {
    lock_ = std::move(previous_lock);
    return false;
  }
  path_ = absolute;
  access_ = SessionAccess::kReadWrite;
  holding_writes_ = false;
  RememberSession(path_);
  emit sessionChanged(path_, false);
  OnStateChanged(controller_->session().state());  // writes at once when data is loaded
  return true;
}

void SessionKeeper::OnStateChanged(SessionState state) {
  if (path_.isEmpty()) return;  // no session file was given to the keeper
  CalibrationSessionComponent& session = controller_->session();
  if (state == SessionState::kNoData || state == SessionState::kLoading) {
    // Nothing to save yet (or a failed load): the file keeps the last session that had data.
    if (state == SessionState::kLoading && !restoring_) KeepPrevious();
    session.SetAutosavePath({});
    return;
  }
  // Said once the load is over (the window clears its banner on every state change).
  if (!pending_message_.isEmpty()) emit message(std::exchange(pending_message_, QString()));
  if (read_only() || holding_writes_) return;
  if (session.autosave_path() != path_.toStdString()) {
    session.SetAutosavePath(path_.toStdString());
    RememberSession(path_);
  }
}

void SessionKeeper::KeepPrevious() {
  if (read_only() || !WorthKeeping(path_)) return;
  const QFileInfo info(path_);
  const QString kept = info.absolutePath() + "/" + info.completeBaseName() + ".kept-" +
                       QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss") + ".json";
  if (!QFile::copy(path_, kept)) {
    holding_writes_ = true;
    pending_message_ = (QString("The previous session in %1 could not be copied to %2, so the new "
                         "data is not autosaved there: choose another session file "
                         "(Session > Save as).").arg(path_, kept));
    return;
  }
  RememberSession(kept);
  pending_message_ = (QString("The previous session in %1 was kept as %2 (Session > Open recent).")
                   .arg(path_, kept));
}

}  // namespace uscal::ui
