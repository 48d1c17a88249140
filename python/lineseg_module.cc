// The Python module `lineseg` (pybind11): the public API of <lineseg/lineseg.h> on numpy
// arrays. Documented in python/README.md; tested by python/lineseg_test.py.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <string>

#include "lineseg/lineseg.h"

namespace py = pybind11;

namespace lineseg {
namespace {

// An H x W or H x W x C (C = 1, 3, 4) uint8/uint16/float array as the cv::Mat SegmentImage
// reads (BGR order, 8 or 16 bit). A uint8/uint16 array in BGR order (or grey) whose pixels are
// contiguous is wrapped without a copy; anything else (RGB order, floats, other strides) is
// converted in one pass. Floats are read as [0, 1] and become 16 bit.
struct ImageView {
  py::array array;  // keeps the buffer alive while `mat` points into it
  cv::Mat mat;
};

template <typename In, typename Out>
void ConvertStrided(const py::buffer_info& info, int channels, bool reverse, double scale,
                    cv::Mat* out) {
  const auto* base = static_cast<const char*>(info.ptr);
  const ssize_t sy = info.strides[0], sx = info.strides[1];
  const ssize_t sc = info.ndim == 3 ? info.strides[2] : 0;
  // Only colour channels are reversed (RGB -> BGR, RGBA -> BGRA).
  const int colour = channels >= 3 ? 3 : channels;
  for (int y = 0; y < out->rows; ++y) {
    Out* row = out->ptr<Out>(y);
    for (int x = 0; x < out->cols; ++x) {
      const char* px = base + y * sy + x * sx;
      for (int c = 0; c < channels; ++c) {
        const int from = reverse && c < colour ? colour - 1 - c : c;
        const double v = static_cast<double>(*reinterpret_cast<const In*>(px + from * sc));
        if constexpr (std::is_floating_point_v<In>) {
          const double s = std::min(std::max(v, 0.0), 1.0) * scale + 0.5;
          row[x * channels + c] = static_cast<Out>(s);
        } else {
          row[x * channels + c] = static_cast<Out>(v);
        }
      }
    }
  }
}

ImageView ToMat(const py::array& array, bool rgb) {
  ImageView view{array, {}};
  const py::buffer_info info = array.request();
  if (info.ndim != 2 && info.ndim != 3) {
    throw py::value_error("image: expected an H x W or H x W x C array, got " +
                          std::to_string(info.ndim) + " dimensions");
  }
  const int rows = static_cast<int>(info.shape[0]), cols = static_cast<int>(info.shape[1]);
  const int channels = info.ndim == 3 ? static_cast<int>(info.shape[2]) : 1;
  if (channels != 1 && channels != 3 && channels != 4) {
    throw py::value_error("image: expected 1, 3 or 4 channels, got " + std::to_string(channels));
  }
  if (rows == 0 || cols == 0) throw py::value_error("image: the array is empty");
  const py::dtype dtype = array.dtype();
  const bool u8 = dtype.is(py::dtype::of<uint8_t>()), u16 = dtype.is(py::dtype::of<uint16_t>());
  const bool f32 = dtype.is(py::dtype::of<float>()), f64 = dtype.is(py::dtype::of<double>());
  if (!u8 && !u16 && !f32 && !f64) {
    throw py::type_error("image: expected dtype uint8, uint16, float32 or float64 (0..1), got " +
                         std::string(py::str(static_cast<const py::handle&>(dtype))));
  }
  const bool reverse = rgb && channels >= 3;
  const int depth = u8 ? CV_8U : CV_16U;
  const int type = CV_MAKETYPE(depth, channels);
  const ssize_t item = info.itemsize;
  const bool pixels_contiguous = info.strides[1] == channels * item &&
                                 (info.ndim == 2 || info.strides[2] == item) &&
                                 info.strides[0] >= cols * channels * item;
  if ((u8 || u16) && !reverse && pixels_contiguous) {
    view.mat = cv::Mat(rows, cols, type, const_cast<void*>(info.ptr),
                       static_cast<size_t>(info.strides[0]));
    return view;
  }
  view.mat.create(rows, cols, type);
  if (u8) ConvertStrided<uint8_t, uint8_t>(info, channels, reverse, 1.0, &view.mat);
  if (u16) ConvertStrided<uint16_t, uint16_t>(info, channels, reverse, 1.0, &view.mat);
  if (f32) ConvertStrided<float, uint16_t>(info, channels, reverse, 65535.0, &view.mat);
  if (f64) ConvertStrided<double, uint16_t>(info, channels, reverse, 65535.0, &view.mat);
  return view;
}

nlohmann::json ToJson(const py::handle& value, const std::string& name) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<long long>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  // numpy scalars (np.float64(3.0), np.int64(2)) as their Python value.
  if (py::hasattr(value, "item") && py::hasattr(value, "dtype")) {
    return ToJson(value.attr("item")(), name);
  }
  throw Error("option " + name + ": expected a number, true/false or a string, got " +
              std::string(py::str(py::type::of(value).attr("__name__"))));
}

// The method's options with `options` (a dict of "section.option": value or of
// section: {option: value}) and keyword options (section__option=value) applied, checked.
SegmenterOptions ResolveOptions(const std::string& method, const py::object& options,
                                const py::kwargs& kwargs) {
  SegmenterOptions o;
  if (method == "paper") {
    o = SegmenterOptions::Paper();
  } else if (method != "lineseg") {
    throw Error("unknown method '" + method + "' (valid: lineseg, paper)");
  }
  nlohmann::json j = nlohmann::json::object();
  auto set = [&j](std::string name, const py::handle& value) {
    const size_t sep = name.find("__");
    if (sep != std::string::npos) name.replace(sep, 2, ".");
    const size_t dot = name.find('.');
    if (dot == std::string::npos) {
      throw Error("option \"" + name + "\": expected section.option (or section__option)");
    }
    j[name.substr(0, dot)][name.substr(dot + 1)] = ToJson(value, name);
  };
  if (!options.is_none()) {
    for (const auto& [key, value] : options.cast<py::dict>()) {
      const std::string name = py::str(key);
      if (py::isinstance<py::dict>(value)) {
        for (const auto& [k2, v2] : value.cast<py::dict>()) {
          set(name + "." + std::string(py::str(k2)), v2);
        }
      } else {
        set(name, value);
      }
    }
  }
  for (const auto& [key, value] : kwargs) set(py::str(key), value);
  ApplyOptionsJson(j, "options", &o);
  return o;
}

py::array_t<float> LinesArray(const std::vector<LineSegment>& lines) {
  py::array_t<float> a({static_cast<ssize_t>(lines.size()), ssize_t{4}});
  auto m = a.mutable_unchecked<2>();
  for (size_t i = 0; i < lines.size(); ++i) {
    m(i, 0) = static_cast<float>(lines[i].p0.x());
    m(i, 1) = static_cast<float>(lines[i].p0.y());
    m(i, 2) = static_cast<float>(lines[i].p1.x());
    m(i, 3) = static_cast<float>(lines[i].p1.y());
  }
  return a;
}

py::array_t<double> RingArray(const Ring& ring) {
  py::array_t<double> a({static_cast<ssize_t>(ring.size()), ssize_t{2}});
  auto m = a.mutable_unchecked<2>();
  for (size_t i = 0; i < ring.size(); ++i) {
    m(i, 0) = ring[i].x();
    m(i, 1) = ring[i].y();
  }
  return a;
}

py::object FromJson(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::object Namespace(py::dict fields) {
  return py::module_::import("types").attr("SimpleNamespace")(**fields);
}

py::object SegmentationObject(const Segmentation& s) {
  py::list regions;
  for (const Region& r : s.regions) {
    py::list polygons;
    for (const Polygon& p : r.polygons) {
      py::list rings;
      rings.append(RingArray(p.outer));
      for (const Ring& h : p.holes) rings.append(RingArray(h));
      polygons.append(rings);
    }
    // Mean colour: the stage-8 YUV mean (OpenCV's BGR2YUV, 0..255) and the same as RGB.
    cv::Mat yuv(1, 1, CV_32FC3,
                cv::Scalar(r.mean_yuv[0] / 255.0, r.mean_yuv[1] / 255.0, r.mean_yuv[2] / 255.0));
    cv::Mat rgb;
    cv::cvtColor(yuv, rgb, cv::COLOR_YUV2RGB);
    const cv::Vec3f c = rgb.at<cv::Vec3f>(0, 0);
    py::dict f;
    f["id"] = r.id;
    f["polygons"] = polygons;
    f["area"] = r.area;
    f["mean_yuv"] = py::make_tuple(r.mean_yuv[0], r.mean_yuv[1], r.mean_yuv[2]);
    f["mean_rgb"] = py::make_tuple(std::clamp(c[0] * 255.0, 0.0, 255.0),
                                   std::clamp(c[1] * 255.0, 0.0, 255.0),
                                   std::clamp(c[2] * 255.0, 0.0, 255.0));
    f["faces"] = r.faces;
    f["neighbours"] = r.neighbours;
    regions.append(Namespace(f));
  }
  py::array_t<int32_t> labels({static_cast<ssize_t>(s.height), static_cast<ssize_t>(s.width)});
  cv::Mat label_mat(s.height, s.width, CV_32S, labels.mutable_data());
  LabelImage(s).copyTo(label_mat);
  py::dict timing;
  timing["preprocess"] = s.timing_ms.preprocess;
  timing["edges"] = s.timing_ms.edges;
  timing["lines"] = s.timing_ms.lines;
  timing["intersections"] = s.timing_ms.intersections;
  timing["polygons"] = s.timing_ms.polygons;
  timing["homogeneity"] = s.timing_ms.homogeneity;
  timing["merge"] = s.timing_ms.merge;
  timing["total"] = s.timing_ms.total;
  py::dict f;
  f["width"] = s.width;
  f["height"] = s.height;
  f["regions"] = regions;
  f["lines"] = LinesArray(s.lines);
  f["labels"] = labels;
  f["timing_ms"] = timing;
  f["params"] = FromJson(s.params);
  f["method"] = s.method;
  f["validation_error"] = s.validation_error;
  return Namespace(f);
}

// The options resolved and the image converted (with the GIL), then `run(image, options)`
// without the GIL, so that Python threads can segment in parallel.
template <typename Run>
auto RunOnImage(const py::array& image, const py::object& options, bool rgb,
                const std::string& method, const py::kwargs& kwargs, Run run) {
  const SegmenterOptions o = ResolveOptions(method, options, kwargs);
  const ImageView view = ToMat(image, rgb);
  py::gil_scoped_release release;  // released before `view` (a numpy reference) goes
  return run(view.mat, o);
}

}  // namespace
}  // namespace lineseg

PYBIND11_MODULE(lineseg, m) {
  using namespace lineseg;
  m.doc() = "lineseg: line-based segmentation of indoor scenes (see python/README.md)";
  m.attr("__version__") = kVersion;
  static py::exception<Error> error(m, "Error", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      error(e.what());
    }
  });

  m.def(
      "segment",
      [](const py::array& image, const py::object& options, bool rgb, const std::string& method,
         const py::kwargs& kwargs) {
        Segmentation s = RunOnImage(image, options, rgb, method, kwargs,
                                    [](const cv::Mat& m, const SegmenterOptions& o) {
                                      return SegmentImage(m, o);
                                    });
        s.method = method;
        return SegmentationObject(s);
      },
      py::arg("image"), py::arg("options") = py::none(), py::kw_only(), py::arg("rgb") = true,
      py::arg("method") = "lineseg",
      R"(segment(image, options=None, *, rgb=True, method="lineseg", **section__option)

Segments one image into regions (the pipeline of `lineseg segment`).

image: H x W (grey) or H x W x 3/4 numpy array, uint8, uint16 or float in [0, 1]; RGB(A)
  channel order unless rgb=False (BGR, as cv2.imread gives).
options: dict {"section.option": value} or {"section": {"option": value}}; keyword
  arguments section__option=value do the same (names: `lineseg segment --list-params`).
method: "lineseg" (the default, the improved method) or "paper".
Returns a namespace: regions (each: id, polygons = list of polygons, each a list of rings
[outer, *holes] as N x 2 float64 arrays of x, y; area; mean_yuv; mean_rgb; faces;
neighbours), lines (N x 4 float32: x0, y0, x1, y1), labels (H x W int32 region id, -1
uncovered), timing_ms (dict), params (every option in effect), width, height,
validation_error. Bad options raise lineseg.Error (a ValueError) naming the option.)");

  m.def(
      "detect_lines",
      [](const py::array& image, const py::object& options, bool rgb, const std::string& method,
         const py::kwargs& kwargs) {
        return LinesArray(RunOnImage(image, options, rgb, method, kwargs,
                                     [](const cv::Mat& m, const SegmenterOptions& o) {
                                       return DetectLines(m, o);
                                     }));
      },
      py::arg("image"), py::arg("options") = py::none(), py::kw_only(), py::arg("rgb") = true,
      py::arg("method") = "lineseg",
      R"(detect_lines(image, options=None, *, rgb=True, method="lineseg", **section__option)

The straight segments of stages 1-5 (the lines segment() uses), as an N x 4 float32 array
x0, y0, x1, y1 in input pixels. Arguments as for segment().)");

  m.def(
      "default_options",
      [](const std::string& method, const py::object& options, const py::kwargs& kwargs) {
        return FromJson(OptionsToJson(ResolveOptions(method, options, kwargs)));
      },
      py::arg("method") = "lineseg", py::arg("options") = py::none(),
      R"(default_options(method="lineseg", options=None, **section__option)

Every option of the method (with the given ones applied and checked), as a nested dict
{"section": {"option": value}}: what segment() would run with.)");
}
