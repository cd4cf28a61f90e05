#include "ui/scene3d_page.h"

#include <QVBoxLayout>

#include "ui/scene3d_widget.h"

namespace uscal::ui {

Scene3DPage::Scene3DPage(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
}

void Scene3DPage::SetScene(const CalibrationScene& scene) {
  scene_ = scene;
  if (view_ != nullptr) view_->SetScene(scene);
}

Scene3DWidget* Scene3DPage::view() {
  if (view_ == nullptr) {
    view_ = new Scene3DWidget(this);
    view_->setObjectName("sceneView");
    layout()->addWidget(view_);
    if (scene_) view_->SetScene(*scene_);
  }
  return view_;
}

void Scene3DPage::showEvent(QShowEvent* event) {
  view();
  QWidget::showEvent(event);
}

}  // namespace uscal::ui
