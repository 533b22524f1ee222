// SPDX-License-Identifier: GPL-3.0-or-later
// Embree 3 adapter: one triangle geometry over a copy of the mesh (Embree wants its vertex
// buffer padded), rtcIntersect1 per ray. `robust` sets RTC_SCENE_FLAG_ROBUST.
#include <embree3/rtcore.h>

#include <atomic>
#include <limits>
#include <stdexcept>
#include <string>

#include "bench/engine_factories.h"

namespace sketch::bench {
namespace {

class EmbreeEngine final : public Engine {
 public:
  explicit EmbreeEngine(bool robust) : robust_(robust) {}
  ~EmbreeEngine() override { release(); }

  void build(const TriangleMesh& mesh, int threads) override {
    release();
    const std::string config = "threads=" + std::to_string(threads < 1 ? 1 : threads);
    device_ = rtcNewDevice(config.c_str());
    if (!device_) throw std::runtime_error("embree: rtcNewDevice failed");
    bytes_ = 0;
    buffer_bytes_ = 0;
    rtcSetDeviceMemoryMonitorFunction(device_, &EmbreeEngine::monitor, this);
    scene_ = rtcNewScene(device_);
    if (robust_) rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                          RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                          mesh.positions.size()));
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
      v[3 * i] = mesh.positions[i].x;
      v[3 * i + 1] = mesh.positions[i].y;
      v[3 * i + 2] = mesh.positions[i].z;
    }
    auto* idx = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(unsigned), mesh.triangles.size()));
    for (std::size_t k = 0; k < mesh.triangles.size(); ++k)
      for (int j = 0; j < 3; ++j)
        idx[3 * k + j] = mesh.triangles[k][j];
    rtcCommitGeometry(geom);
    buffer_bytes_ = bytes_.load();  // the mesh copy, not the structure
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device_) != RTC_ERROR_NONE)
      throw std::runtime_error("embree: scene build failed");
  }

  void cast(std::span<const Ray> rays, std::span<CastResult> out) const override {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      RTCRayHit rh;
      rh.ray.org_x = r.origin.x;
      rh.ray.org_y = r.origin.y;
      rh.ray.org_z = r.origin.z;
      rh.ray.dir_x = r.direction.x;
      rh.ray.dir_y = r.direction.y;
      rh.ray.dir_z = r.direction.z;
      rh.ray.tnear = r.t_min;
      rh.ray.tfar = r.t_max;
      rh.ray.time = 0;
      rh.ray.mask = 0xffffffffu;
      rh.ray.id = 0;
      rh.ray.flags = 0;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene_, &context, &rh);
      CastResult& o = out[i];
      o.hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      o.t = o.hit ? rh.ray.tfar : -1.0f;
      o.triangle = o.hit ? rh.hit.primID : 0;
    }
  }

  std::size_t bytes() const override {
    const long long b = bytes_.load() - buffer_bytes_;
    return b > 0 ? std::size_t(b) : 0;
  }

  void release() override {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
    scene_ = nullptr;
    device_ = nullptr;
  }

 private:
  static bool monitor(void* self, ssize_t bytes, bool) {
    static_cast<EmbreeEngine*>(self)->bytes_ += bytes;
    return true;
  }

  bool robust_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  std::atomic<long long> bytes_{0};
  long long buffer_bytes_ = 0;
};

}  // namespace

std::unique_ptr<Engine> make_embree_engine(bool robust) {
  return std::make_unique<EmbreeEngine>(robust);
}

}  // namespace sketch::bench
