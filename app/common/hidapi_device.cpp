// SPDX-License-Identifier: GPL-3.0-or-later
#include "common/hidapi_device.h"

#include <fcntl.h>
#include <hidapi.h>
#include <linux/hidraw.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <tuple>

namespace sketch::app {

using tablet::TabletDeviceError;
using tablet::TabletDeviceInfo;

namespace {

void init_hidapi() {
  static std::once_flag once;
  static int status = 0;
  std::call_once(once, [] { status = hid_init(); });
  if (status != 0) throw TabletDeviceError("hidapi initialisation failed");
}

std::string utf8(const wchar_t* w) {
  std::string out;
  if (w == nullptr) return out;
  for (; *w; ++w) {
    const std::uint32_t c = std::uint32_t(*w);
    if (c < 0x80) {
      out += char(c);
    } else if (c < 0x800) {
      out += char(0xC0 | (c >> 6));
      out += char(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += char(0xE0 | (c >> 12));
      out += char(0x80 | ((c >> 6) & 0x3F));
      out += char(0x80 | (c & 0x3F));
    } else if (c < 0x110000) {
      out += char(0xF0 | (c >> 18));
      out += char(0x80 | ((c >> 12) & 0x3F));
      out += char(0x80 | ((c >> 6) & 0x3F));
      out += char(0x80 | (c & 0x3F));
    }
  }
  return out;
}

std::string hid_error_text(hid_device* dev) {
  const wchar_t* e = hid_error(dev);
  const std::string s = utf8(e);
  return s.empty() ? std::string("unknown error") : s;
}

std::uint32_t linux_bus(hid_bus_type bus) {
  switch (bus) {
    case HID_API_BUS_USB:
      return 0x03;
    case HID_API_BUS_BLUETOOTH:
      return 0x05;
    case HID_API_BUS_I2C:
      return 0x18;
    case HID_API_BUS_SPI:
      return 0x1C;
    default:
      return 0;
  }
}

TabletDeviceInfo to_info(const hid_device_info& d) {
  TabletDeviceInfo i;
  i.path = d.path ? d.path : "";
  i.bus = linux_bus(d.bus_type);
  i.vendor_id = d.vendor_id;
  i.product_id = d.product_id;
  i.manufacturer = utf8(d.manufacturer_string);
  i.product = utf8(d.product_string);
  i.serial = utf8(d.serial_number);
  i.usage_page = d.usage_page;
  i.usage = d.usage;
  i.interface_number = d.interface_number;
  return i;
}

class HidapiDevice : public tablet::TabletDevice {
 public:
  explicit HidapiDevice(const std::string& path) : path_(path) {
    init_hidapi();
    dev_ = hid_open_path(path.c_str());
    if (dev_ == nullptr)
      throw TabletDeviceError("cannot open " + path + ": " + hid_error_text(nullptr));
    info_.path = path;
    if (const hid_device_info* d = hid_get_device_info(dev_)) {
      info_ = to_info(*d);
      info_.path = path;
    }
  }
  ~HidapiDevice() override { hid_close(dev_); }
  HidapiDevice(const HidapiDevice&) = delete;
  HidapiDevice& operator=(const HidapiDevice&) = delete;

  TabletDeviceInfo info() const override { return info_; }
  std::vector<std::uint8_t> report_descriptor() override { return read_hidraw_descriptor(path_); }

  std::size_t read_report(std::span<std::uint8_t> buffer, int timeout_ms) override {
    const int n = hid_read_timeout(dev_, buffer.data(), buffer.size(), timeout_ms);
    // hidraw: an unplugged device makes poll() report an error/hang-up, so the read fails.
    if (n < 0) throw TabletDeviceError("reading " + path_ + " failed: " + hid_error_text(dev_));
    return std::size_t(n);
  }

 private:
  std::string path_;
  hid_device* dev_ = nullptr;
  TabletDeviceInfo info_;
};

}  // namespace

std::vector<TabletDeviceInfo> enumerate_hid_devices(bool digitizers_only) {
  init_hidapi();
  hid_device_info* list = hid_enumerate(0, 0);
  std::vector<TabletDeviceInfo> out;
  std::set<std::tuple<std::string, std::uint16_t, std::uint16_t>> seen;
  for (hid_device_info* d = list; d != nullptr; d = d->next) {
    if (digitizers_only && d->usage_page != 0x0D) continue;
    TabletDeviceInfo i = to_info(*d);
    if (seen.insert({i.path, i.usage_page, i.usage}).second) out.push_back(std::move(i));
  }
  hid_free_enumeration(list);
  return out;
}

std::unique_ptr<tablet::TabletDevice> open_hid_device(const std::string& path) {
  return std::make_unique<HidapiDevice>(path);
}

std::vector<std::uint8_t> read_hidraw_descriptor(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string node = slash == std::string::npos ? path : path.substr(slash + 1);
  if (node.rfind("hidraw", 0) == 0) {
    std::ifstream sysfs("/sys/class/hidraw/" + node + "/device/report_descriptor",
                        std::ios::binary);
    if (sysfs) {
      std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(sysfs)),
                                      std::istreambuf_iterator<char>());
      if (!bytes.empty()) return bytes;
    }
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    throw TabletDeviceError("cannot read the report descriptor of " + path + ": " +
                            std::strerror(errno));
  int size = 0;
  hidraw_report_descriptor desc{};
  const bool ok = ::ioctl(fd, HIDIOCGRDESCSIZE, &size) == 0 && size > 0 &&
                  size <= HID_MAX_DESCRIPTOR_SIZE &&
                  (desc.size = std::uint32_t(size), ::ioctl(fd, HIDIOCGRDESC, &desc) == 0);
  const int err = errno;
  ::close(fd);
  if (!ok) throw TabletDeviceError("HIDIOCGRDESC on " + path + " failed: " + std::strerror(err));
  return std::vector<std::uint8_t>(desc.value, desc.value + desc.size);
}

}  // namespace sketch::app
