#include "ui/live_run_marker.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace uscal::ui {

QString LiveRunMarkerPath(const QString& session_path) {
  QString base = session_path;
  if (base.endsWith(".json")) base.chop(5);
  return base + ".live.json";
}

bool WriteLiveRunMarker(const QString& path, const LiveRunMarker& marker, QString* error) {
  QJsonObject json;
  json["recording"] = marker.recording;
  json["observations"] = marker.observations;
  json["phantom"] = QString(PhantomName(marker.phantom));
  json["target_mm"] = marker.target_mm;
  if (marker.roi) {
    const RectangleRoi& r = marker.roi->rectangle;
    json["roi"] = QJsonArray{r.x, r.y, r.width, r.height};
  }
  QSaveFile file(path);  // atomic: the whole marker or the previous state
  if (!file.open(QIODevice::WriteOnly) || file.write(QJsonDocument(json).toJson()) < 0 ||
      !file.commit()) {
    if (error != nullptr) *error = QString("%1: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

std::optional<LiveRunMarker> ReadLiveRunMarker(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return std::nullopt;
  const QJsonObject json = QJsonDocument::fromJson(file.readAll()).object();
  const std::optional<Phantom> phantom = ParsePhantom(json["phantom"].toString().toStdString());
  if (!phantom || !json["recording"].isString() || json["recording"].toString().isEmpty()) {
    return std::nullopt;
  }
  LiveRunMarker marker;
  marker.recording = json["recording"].toString();
  marker.observations = json["observations"].toString();
  marker.phantom = *phantom;
  marker.target_mm = json["target_mm"].toDouble(0.5);
  const QJsonArray roi = json["roi"].toArray();
  if (roi.size() == 4) {
    marker.roi =
        RoiShape::Rectangle(roi[0].toInt(), roi[1].toInt(), roi[2].toInt(), roi[3].toInt());
  }
  return marker;
}

void RemoveLiveRunMarker(const QString& path) { QFile::remove(path); }

}  // namespace uscal::ui
