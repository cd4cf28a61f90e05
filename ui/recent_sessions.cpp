#include "ui/recent_sessions.h"

#include <QFileInfo>
#include <QSettings>

namespace uscal::ui {

namespace {
constexpr const char* kKey = "recentSessions";
}  // namespace

QStringList RecentSessions() {
  QStringList existing;
  for (const QString& path : QSettings().value(kKey).toStringList()) {
    if (QFileInfo::exists(path)) existing.append(path);
  }
  return existing;
}

void RememberSession(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList list = RecentSessions();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kRecentSessionCount) list.removeLast();
  QSettings().setValue(kKey, list);
}

}  // namespace uscal::ui
