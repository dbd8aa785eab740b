#include "widgets/robot_view.h"

#include <GL/gl.h>

#include <QLabel>
#include <QMouseEvent>
#include <QPaintEvent>
#include <QPainter>
#include <QWheelEvent>
#include <QtMath>
#include <cmath>

namespace dyret {

namespace {

const QColor kLegColours[4] = {QColor(220, 60, 60), QColor(60, 160, 60), QColor(60, 90, 220),
                               QColor(220, 160, 30)};

void loadMatrix(const QMatrix4x4& m) {
  glLoadMatrixf(m.constData());
}

void multiply(const Eigen::Isometry3d& pose) {
  float m[16];
  const Eigen::Matrix4d matrix = pose.matrix();
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      m[c * 4 + r] = static_cast<float>(matrix(r, c));
    }
  }
  glMultMatrixf(m);
}

void box(double sx, double sy, double sz) {
  const float x = float(sx / 2), y = float(sy / 2), z = float(sz / 2);
  const float faces[6][4][3] = {{{x, -y, -z}, {x, y, -z}, {x, y, z}, {x, -y, z}},
                                {{-x, -y, -z}, {-x, -y, z}, {-x, y, z}, {-x, y, -z}},
                                {{-x, y, -z}, {-x, y, z}, {x, y, z}, {x, y, -z}},
                                {{-x, -y, -z}, {x, -y, -z}, {x, -y, z}, {-x, -y, z}},
                                {{-x, -y, z}, {x, -y, z}, {x, y, z}, {-x, y, z}},
                                {{-x, -y, -z}, {-x, y, -z}, {x, y, -z}, {x, -y, -z}}};
  const float normals[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  glBegin(GL_QUADS);
  for (int f = 0; f < 6; ++f) {
    glNormal3fv(normals[f]);
    for (int v = 0; v < 4; ++v) {
      glVertex3fv(faces[f][v]);
    }
  }
  glEnd();
}

void cylinder(double radius, double length) {
  const int n = 16;
  const float r = float(radius), h = float(length / 2);
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= n; ++i) {
    const float a = float(2 * M_PI * i / n);
    glNormal3f(std::cos(a), std::sin(a), 0);
    glVertex3f(r * std::cos(a), r * std::sin(a), -h);
    glVertex3f(r * std::cos(a), r * std::sin(a), h);
  }
  glEnd();
  for (float side : {-1.0F, 1.0F}) {
    glBegin(GL_TRIANGLE_FAN);
    glNormal3f(0, 0, side);
    glVertex3f(0, 0, side * h);
    for (int i = 0; i <= n; ++i) {
      const float a = float(2 * M_PI * i / n) * side;
      glVertex3f(r * std::cos(a), r * std::sin(a), side * h);
    }
    glEnd();
  }
}

void sphere(double radius) {
  const int stacks = 8, slices = 12;
  const float r = float(radius);
  for (int i = 0; i < stacks; ++i) {
    const float a0 = float(M_PI * (-0.5 + double(i) / stacks));
    const float a1 = float(M_PI * (-0.5 + double(i + 1) / stacks));
    glBegin(GL_QUAD_STRIP);
    for (int j = 0; j <= slices; ++j) {
      const float b = float(2 * M_PI * j / slices);
      for (float a : {a1, a0}) {
        const float x = std::cos(a) * std::cos(b), y = std::cos(a) * std::sin(b), z = std::sin(a);
        glNormal3f(x, y, z);
        glVertex3f(r * x, r * y, r * z);
      }
    }
    glEnd();
  }
}

/// A colour for a surface: brown carpets, grey concrete, blue-white ice, sand, gravel, grass.
QColor surfaceColour(const Surface& s) {
  if (s.name.find("grass") != std::string::npos)
    return QColor(105, 150, 85);
  if (s.name.find("ice") != std::string::npos)
    return QColor(200, 225, 240);
  if (s.name.find("sand") != std::string::npos)
    return QColor(220, 200, 150);
  if (s.name.find("gravel") != std::string::npos)
    return QColor(150, 145, 140);
  if (s.name.find("concrete") != std::string::npos)
    return QColor(175, 175, 170);
  if (s.name.find("soft") != std::string::npos)
    return QColor(120, 95, 130);
  return QColor(110, 120, 140);
}

}  // namespace

RobotView::RobotView(QWidget* parent) : QWidget(parent), readout_label_(new QLabel(this)) {
  setMinimumSize(320, 240);
  // The picture covers every pixel: Qt need not clear the background first.
  setAttribute(Qt::WA_OpaquePaintEvent);
  // The readout is a child widget over the GL picture (Qt composites it).
  readout_label_->setObjectName("readout");
  readout_label_->setStyleSheet(
      "QLabel { background: rgba(0, 0, 0, 150); color: #eef2f5; padding: 8px; border-radius: 6px; "
      "}");
  readout_label_->move(10, 10);
  updateReadout();
  setFocusPolicy(Qt::StrongFocus);
}

void RobotView::showScene(const SceneSnapshot& scene, const LiveReadout& readout) {
  scene_ = scene;
  readout_ = readout;
  updateReadout();
  if (follow_) {
    const auto p = scene.base_pose.translation();
    camera_.setTarget(QVector3D(float(p.x()), float(p.y()), 0.3F));
  }
  update();
}

void RobotView::resetView() {
  camera_.reset();
  update();
}

RobotView::~RobotView() {
  if (context_ && context_->makeCurrent(&surface_)) {
    framebuffer_.reset();
    glDeleteLists(meshes_, 3);
    context_->doneCurrent();
  }
}

bool RobotView::makeCurrent() {
  if (context_) {
    return context_->makeCurrent(&surface_);
  }
  if (!gl_failure_.isEmpty()) {
    return false;
  }
  context_ = std::make_unique<QOpenGLContext>();
  surface_.setFormat(context_->format());
  surface_.create();
  if (!context_->create() || !surface_.isValid() || !context_->makeCurrent(&surface_)) {
    context_.reset();
    gl_failure_ = tr("No OpenGL here: the 3D view cannot draw (the simulation still runs).");
    return false;
  }
  // The three unit meshes go to the GL once, as display lists; a frame only places them.
  meshes_ = glGenLists(3);
  glNewList(meshes_ + 0, GL_COMPILE);
  box(1, 1, 1);
  glEndList();
  glNewList(meshes_ + 1, GL_COMPILE);
  cylinder(1, 1);
  glEndList();
  glNewList(meshes_ + 2, GL_COMPILE);
  sphere(1);
  glEndList();
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glEnable(GL_COLOR_MATERIAL);
  glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
  glEnable(GL_NORMALIZE);
  glShadeModel(GL_SMOOTH);
  const GLfloat ambient[] = {0.35F, 0.35F, 0.38F, 1.0F};
  const GLfloat diffuse[] = {0.8F, 0.8F, 0.78F, 1.0F};
  glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  return true;
}

void RobotView::drawGround() {
  const Surface surface = scene_ ? scene_->surface : Surface{};
  const QColor colour = surfaceColour(surface);
  const QVector3D centre = camera_.target();
  const float half = 3.0F;
  const float cx = std::round(centre.x() * 10) / 10, cy = std::round(centre.y() * 10) / 10;
  const std::vector<SceneSnapshot::Patch> no_patches;
  const auto& patches = scene_ ? scene_->ground_patches : no_patches;
  // A course's patches each in their surface's colour; one surface in its own.
  const auto colourAt = [&](double x, double y) {
    for (const SceneSnapshot::Patch& p : patches) {
      if (x >= p.x_min_m && x <= p.x_max_m && y >= p.y_min_m && y <= p.y_max_m) {
        return surfaceColour(p.surface);
      }
    }
    return colour;
  };
  glColor3f(colour.redF(), colour.greenF(), colour.blueF());
  if (scene_ && scene_->ground_columns > 0 && scene_->ground_heights_m) {
    // Rough ground: the heightfield around the robot, every other sample.
    const int nx = scene_->ground_columns;
    const int ny = scene_->ground_rows;
    const double spacing = scene_->ground_spacing_m;
    const double ox = scene_->ground_origin_m.x();
    const double oy = scene_->ground_origin_m.y();
    const int step = 2;
    const auto h = [&](int i, int j) {
      return (*scene_->ground_heights_m)[static_cast<std::size_t>(j) * nx + i];
    };
    const int i0 = std::max(0, int((cx - half - ox) / spacing)),
              i1 = std::min(nx - 1 - step, int((cx + half - ox) / spacing));
    const int j0 = std::max(0, int((cy - half - oy) / spacing)),
              j1 = std::min(ny - 1 - step, int((cy + half - oy) / spacing));
    for (int j = j0; j < j1; j += step) {
      glBegin(GL_TRIANGLE_STRIP);
      for (int i = i0; i <= i1; i += step) {
        for (int jj : {j, j + step}) {
          const float dx =
              float((h(std::min(i + 1, nx - 1), jj) - h(std::max(i - 1, 0), jj)) / (2 * spacing));
          const float dy =
              float((h(i, std::min(jj + 1, ny - 1)) - h(i, std::max(jj - 1, 0))) / (2 * spacing));
          const double x = ox + i * spacing;
          const double y = oy + jj * spacing;
          if (!patches.empty()) {
            const QColor c = colourAt(x, y);
            glColor3f(c.redF(), c.greenF(), c.blueF());
          }
          glNormal3f(-dx, -dy, 1);
          glVertex3f(float(x), float(y), h(i, jj));
        }
      }
      glEnd();
    }
  } else if (!patches.empty()) {
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    for (const SceneSnapshot::Patch& p : patches) {
      const QColor c = surfaceColour(p.surface);
      glColor3f(c.redF(), c.greenF(), c.blueF());
      glVertex3f(float(p.x_min_m), float(p.y_min_m), 0);
      glVertex3f(float(p.x_max_m), float(p.y_min_m), 0);
      glVertex3f(float(p.x_max_m), float(p.y_max_m), 0);
      glVertex3f(float(p.x_min_m), float(p.y_max_m), 0);
    }
    glEnd();
  } else {
    glNormal3f(0, 0, 1);
    glBegin(GL_QUADS);
    glVertex3f(cx - half, cy - half, 0);
    glVertex3f(cx + half, cy - half, 0);
    glVertex3f(cx + half, cy + half, 0);
    glVertex3f(cx - half, cy + half, 0);
    glEnd();
  }
  // Grid lines every 10 cm, stronger every metre.
  glDisable(GL_LIGHTING);
  glBegin(GL_LINES);
  for (int k = -30; k <= 30; ++k) {
    const float shade = (k % 10 == 0) ? 0.25F : 0.12F;
    glColor4f(1, 1, 1, shade);
    const float v = k * 0.1F;
    glVertex3f(cx + v, cy - half, 0.001F);
    glVertex3f(cx + v, cy + half, 0.001F);
    glVertex3f(cx - half, cy + v, 0.001F);
    glVertex3f(cx + half, cy + v, 0.001F);
  }
  glEnd();
  glEnable(GL_LIGHTING);
}

void RobotView::drawShape(const SceneShape& shape) {
  glPushMatrix();
  multiply(shape.pose);
  glColor4f(shape.rgba[0], shape.rgba[1], shape.rgba[2], shape.rgba[3]);
  // Scaled unit meshes (GL_NORMALIZE keeps the lighting right).
  switch (shape.type) {
    case Shape::Type::kBox:
      glScaled(shape.size.x(), shape.size.y(), shape.size.z());
      glCallList(meshes_ + 0);
      break;
    case Shape::Type::kCylinder:
      glScaled(shape.size.x(), shape.size.x(), shape.size.y());
      glCallList(meshes_ + 1);
      break;
    case Shape::Type::kSphere:
      glScaled(shape.size.x(), shape.size.x(), shape.size.x());
      glCallList(meshes_ + 2);
      break;
  }
  glPopMatrix();
}

void RobotView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const qreal ratio = devicePixelRatioF();
  const QSize size_px(std::max(1, int(width() * ratio)), std::max(1, int(height() * ratio)));
  if (!makeCurrent()) {
    painter.fillRect(rect(), QColor(40, 46, 56));
    painter.setPen(QColor(238, 242, 245));
    painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, gl_failure_);
    return;
  }
  if (!framebuffer_ || framebuffer_->size() != size_px) {
    framebuffer_ = std::make_unique<QOpenGLFramebufferObject>(
        size_px, QOpenGLFramebufferObject::CombinedDepthStencil);
    // Rows of 32-bit pixels in the memory order of QImage::Format_RGB32 (BGRA bytes).
    picture_ = QImage(size_px, QImage::Format_RGB32);
    picture_.setDevicePixelRatio(ratio);
  }
  framebuffer_->bind();
  renderScene(size_px.width(), size_px.height());
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, size_px.width(), size_px.height(), GL_BGRA, GL_UNSIGNED_BYTE, picture_.bits());
  framebuffer_->release();
  context_->doneCurrent();
  painter.drawImage(0, 0, picture_);
  ++frames_;
}

void RobotView::renderScene(int width_px, int height_px) {
  glEnable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glClearColor(0.16F, 0.18F, 0.22F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glViewport(0, 0, width_px, height_px);
  glMatrixMode(GL_PROJECTION);
  // Upside down, so that the rows read back start with the picture's top row, as QImage's do.
  QMatrix4x4 flip;
  flip.scale(1.0F, -1.0F, 1.0F);
  loadMatrix(flip * camera_.projection(float(width_px) / float(height_px)));
  glMatrixMode(GL_MODELVIEW);
  loadMatrix(camera_.view());
  const GLfloat light[] = {0.4F, -0.6F, 1.0F, 0.0F};
  glLightfv(GL_LIGHT0, GL_POSITION, light);

  drawGround();
  if (scene_) {
    for (const SceneShape& shape : scene_->shapes) {
      drawShape(shape);
    }
    glDisable(GL_LIGHTING);
    glLineWidth(2.0F);
    for (int leg = 0; leg < 4; ++leg) {
      const QColor c = kLegColours[leg];
      glBegin(GL_LINE_STRIP);
      const auto& trace = scene_->foot_traces[leg];
      for (std::size_t i = 0; i < trace.size(); ++i) {
        glColor4f(c.redF(), c.greenF(), c.blueF(), float(i + 1) / trace.size());
        glVertex3d(trace[i].x(), trace[i].y(), trace[i].z() - 0.012);
      }
      glEnd();
    }
    glPointSize(7.0F);
    glBegin(GL_POINTS);
    glColor3f(1.0F, 0.25F, 0.2F);
    for (const auto& p : scene_->contact_points) {
      glVertex3d(p.x(), p.y(), p.z() + 0.002);
    }
    glEnd();
    glEnable(GL_LIGHTING);
  }
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_LIGHTING);
}

void RobotView::updateReadout() {
  const QString cot =
      readout_.cost_of_transport ? QString::number(*readout_.cost_of_transport, 'f', 1) : "-";
  const QString status = QString::fromStdString(readout_.status).toHtmlEscaped();
  const QString state =
      !status.isEmpty()  ? (readout_.alarm ? QString("<b style='color:#ff7864'>%1</b>").arg(status)
                                           : QString("<b style='color:#f5b041'>%1</b>").arg(status))
      : readout_.fallen  ? tr("<b style='color:#ff7864'>FALLEN</b> (Ctrl+R resets)")
      : readout_.walking ? tr("walking")
                         : tr("standing");
  readout_label_->setText(
      tr("t %1 s &nbsp; %2<br>speed %3 m/min<br>stability %4<br>cost of transport %5<br>power %6 W")
          .arg(readout_.time_s, 0, 'f', 1)
          .arg(state)
          .arg(readout_.speed_m_per_min, 0, 'f', 2)
          .arg(readout_.stability, 0, 'f', 3)
          .arg(cot)
          .arg(readout_.power_w, 0, 'f', 0));
  readout_label_->adjustSize();
}

void RobotView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->pos();
}

void RobotView::mouseMoveEvent(QMouseEvent* event) {
  const QPoint delta = event->pos() - last_mouse_;
  last_mouse_ = event->pos();
  if (event->buttons() & Qt::LeftButton) {
    camera_.rotate(float(delta.x()), float(delta.y()));
  } else if (event->buttons() & (Qt::RightButton | Qt::MiddleButton)) {
    follow_ = false;
    camera_.pan(float(delta.x()), float(delta.y()), height());
  }
  update();
}

void RobotView::wheelEvent(QWheelEvent* event) {
  camera_.zoom(float(event->angleDelta().y()) / 120.0F);
  update();
}

}  // namespace dyret
