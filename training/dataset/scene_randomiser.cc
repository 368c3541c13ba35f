#include "training/dataset/scene_randomiser.h"

#include <algorithm>

namespace mjr::training {

SceneRandomiser::SceneRandomiser(mjModel* m) : m_(m) {
  light_pos_.assign(m->light_pos, m->light_pos + 3 * m->nlight);
  light_diffuse_.assign(m->light_diffuse, m->light_diffuse + 3 * m->nlight);
  mat_rgba_.assign(m->mat_rgba, m->mat_rgba + 4 * m->nmat);
  for (int i = 0; i < 3; ++i) {
    head_diffuse_[i] = m->vis.headlight.diffuse[i];
    head_ambient_[i] = m->vis.headlight.ambient[i];
  }
}

void SceneRandomiser::Restore() {
  std::copy(light_pos_.begin(), light_pos_.end(), m_->light_pos);
  std::copy(light_diffuse_.begin(), light_diffuse_.end(), m_->light_diffuse);
  std::copy(mat_rgba_.begin(), mat_rgba_.end(), m_->mat_rgba);
  for (int i = 0; i < 3; ++i) {
    m_->vis.headlight.diffuse[i] = head_diffuse_[i];
    m_->vis.headlight.ambient[i] = head_ambient_[i];
  }
}

void SceneRandomiser::Apply(const RandomiseSettings& settings, Rng& rng) {
  Restore();
  if (settings.lighting) {
    // Lights: intensity and a shift in the horizontal plane. Fixed draw count per light.
    for (int l = 0; l < m_->nlight; ++l) {
      const double gain = rng.Uniform(0.55, 1.35);
      const double dx = rng.Uniform(-0.4, 0.4), dy = rng.Uniform(-0.4, 0.4);
      for (int i = 0; i < 3; ++i) {
        m_->light_diffuse[3 * l + i] =
            static_cast<float>(std::min(1.0, light_diffuse_[3 * l + i] * gain));
      }
      m_->light_pos[3 * l + 0] = light_pos_[3 * l + 0] + dx;
      m_->light_pos[3 * l + 1] = light_pos_[3 * l + 1] + dy;
    }
    const double head = rng.Uniform(0.6, 1.4);
    for (int i = 0; i < 3; ++i) {
      m_->vis.headlight.diffuse[i] = static_cast<float>(std::min(1.0, head_diffuse_[i] * head));
      m_->vis.headlight.ambient[i] = static_cast<float>(std::min(1.0, head_ambient_[i] * head));
    }
  }
  if (settings.colours) {
    for (int k = 0; k < m_->nmat; ++k) {
      for (int i = 0; i < 3; ++i) {
        const double v = mat_rgba_[4 * k + i] * rng.Uniform(0.85, 1.15);
        m_->mat_rgba[4 * k + i] = static_cast<float>(std::clamp(v, 0.0, 1.0));
      }
    }
  }
}

}  // namespace mjr::training
