// artis_ros: the ROS 1 node of ARTiS (README "On a robot").
//
// Subscribes to an image topic (`image`, remap it; through image_transport,
// transport from ~image_transport, default "raw"), pushes every image with
// its header stamp into an artis::online::OnlineRecognizer and publishes
//  * ~estimate (artis_msgs/Estimate): header = the image's header, then the
//    fields of online::Estimate;
//  * ~actions (artis_msgs/Actions, latched): the action names;
//  * ~overlay (sensor_msgs/Image, bgr8): the live overlay (online/overlay.h),
//    drawn only while someone subscribes.
// Parameters (private; the names of artis_online's flags): reference (video,
// image folder, clip list or HDF5 feature file; required), ref_labels
// (required), actions, method (fhdof), hysteresis, min_confidence,
// next_rule, ds, window, fps (of the camera; 0: 30), threads, track/...
// (every option of the step tracker, method track, by artis_online's
// --track.* names: track/fixed_lag for --track.fixed_lag (each estimate also
// carries the step of the frame that many frames back, smoothed),
// track/confidence, track/emission/beta, track/emission/impute_blocks (a
// list, or "1280,300" as on the command line), ...), features/stack/methods
// and features/stack/weights (the track method's stack, as artis_match's
// --features.stack.*: "cnn,hofmbh,hands" or a list), ref_video (for
// the overlay; default: reference unless it is a feature file),
// overlay_height, queue_size (1: the newest image, a robot's choice; more to
// process every image of a recording).
#include <cv_bridge/cv_bridge.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "artis/features/stacked_features.h"
#include "artis/io/labels.h"
#include "artis/online/online_recognizer.h"
#include "artis/online/overlay.h"
#include "artis/util/options_json.h"
#include "artis/util/options_yaml.h"
#include "artis_msgs/Actions.h"
#include "artis_msgs/Estimate.h"

namespace {

template <typename T>
T Param(const ros::NodeHandle& nh, const std::string& name, const T& fallback) {
  T value = fallback;
  nh.param(name, value, fallback);
  return value;
}

// A parameter tree (XmlRpc) as JSON: structs as objects, arrays, scalars.
nlohmann::json ParamJson(XmlRpc::XmlRpcValue v, const std::string& name) {
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeBoolean:
      return static_cast<bool>(v);
    case XmlRpc::XmlRpcValue::TypeInt:
      return static_cast<int>(v);
    case XmlRpc::XmlRpcValue::TypeDouble:
      return static_cast<double>(v);
    case XmlRpc::XmlRpcValue::TypeString:
      return static_cast<std::string>(v);
    case XmlRpc::XmlRpcValue::TypeArray: {
      nlohmann::json a = nlohmann::json::array();
      for (int i = 0; i < v.size(); ++i) a.push_back(ParamJson(v[i], name));
      return a;
    }
    case XmlRpc::XmlRpcValue::TypeStruct: {
      nlohmann::json o = nlohmann::json::object();
      for (auto it = v.begin(); it != v.end(); ++it)
        o[it->first] = ParamJson(it->second, name + "/" + it->first);
      return o;
    }
    default:
      throw std::invalid_argument("artis_ros: the parameter ~" + name +
                                  " has a type options cannot take");
  }
}

// The parameter namespace ~name as a JSON object; false where it is not set.
// Throws naming it where it is a single value.
bool ParamTree(const ros::NodeHandle& nh,
               const std::string& name,
               nlohmann::json* j) {
  XmlRpc::XmlRpcValue tree;
  if (!nh.getParam(name, tree)) return false;
  *j = ParamJson(tree, name);
  if (!j->is_object()) {
    throw std::invalid_argument("artis_ros: ~" + name +
                                " must be a namespace of parameters, got " +
                                j->dump());
  }
  return true;
}

// The options under the parameter namespace ~name, by their option names
// (nested: ~track/emission/beta); text values as a flag gives them. Throws
// naming the parameter on an unknown key or a bad value.
template <class T>
void ApplyParamTree(const ros::NodeHandle& nh,
                    const std::string& name,
                    T* options) {
  nlohmann::json j;
  if (!ParamTree(nh, name, &j)) return;
  artis::util::ApplyOptionsJson(
      artis::util::internal::TypeYamlScalars<T>(j, ""), options, "~" + name);
}

std::string RequiredParam(const ros::NodeHandle& nh, const std::string& name) {
  std::string value;
  if (!nh.getParam(name, value) || value.empty()) {
    throw std::invalid_argument("artis_ros: the parameter ~" + name +
                                " is required");
  }
  return value;
}

class ArtisNode {
 public:
  ArtisNode(ros::NodeHandle nh, ros::NodeHandle pnh)
      : nh_(nh), pnh_(pnh), it_(nh), pit_(pnh) {
    namespace online = artis::online;
    const std::string reference = RequiredParam(pnh_, "reference");
    const std::string ref_labels_path = RequiredParam(pnh_, "ref_labels");
    const std::string actions_path = Param<std::string>(pnh_, "actions", "");
    online::OnlineRecognizerOptions o;
    o.method = online::OnlineMethodFromString(
        Param<std::string>(pnh_, "method", "fhdof"));
    o.hysteresis_frames = Param(pnh_, "hysteresis", o.hysteresis_frames);
    o.min_confidence = Param(pnh_, "min_confidence", o.min_confidence);
    o.next_action_rule = online::NextActionRuleFromString(
        Param<std::string>(pnh_, "next_rule", "first_pending"));
    o.search.ds = Param(pnh_, "ds", o.search.ds);
    o.seqslam.search.ds = o.search.ds;
    o.pooling.window = Param(pnh_, "window", o.pooling.window);
    const double fps = Param(pnh_, "fps", 0.0);
    o.fps = fps > 0.0 ? fps : 30.0;
    o.num_threads = Param(pnh_, "threads", o.num_threads);
    // The tracker's options by artis_online's --track.* names
    // (~track/fixed_lag, ~track/emission/beta, ...).
    ApplyParamTree(pnh_, "track", &o.tracker);
    // The track method's stack by artis_match's --features.stack.* names.
    if (nlohmann::json stack; ParamTree(pnh_, "features/stack", &stack)) {
      // Checked as the stack's options JSON (methods, weights, a block's
      // options by its method's name).
      artis::features::MergeStackOptionsJson(
          stack.dump(), &o.track_features, "~features/stack");
    }

    std::vector<std::string> actions;
    if (!actions_path.empty())
      actions = artis::io::ReadActionList(actions_path);
    const artis::io::RunLabels labels =
        artis::io::ReadRunLabels(ref_labels_path, actions);
    recognizer_ =
        online::OnlineRecognizer::FromReference(reference, labels, actions, o);

    online::OverlayOptions overlay;
    overlay.panel_height = Param(pnh_, "overlay_height", overlay.panel_height);
    renderer_.emplace(recognizer_->actions(),
                      recognizer_->reference_labels(),
                      recognizer_->reference_frames(),
                      overlay);
    std::string ref_video = Param<std::string>(pnh_, "ref_video", "");
    if (ref_video.empty()) {
      const std::string ext =
          std::filesystem::path(reference).extension().string();
      if (ext != ".h5" && ext != ".hdf5") ref_video = reference;
    }
    ref_video_ = ref_video;

    estimate_pub_ = pnh_.advertise<artis_msgs::Estimate>("estimate", 100);
    actions_pub_ = pnh_.advertise<artis_msgs::Actions>("actions", 1, true);
    overlay_pub_ = pit_.advertise("overlay", 1);
    artis_msgs::Actions names;
    names.header.stamp = ros::Time::now();
    names.names = recognizer_->actions();
    actions_pub_.publish(names);

    const int queue = Param(pnh_, "queue_size", 1);
    const image_transport::TransportHints hints(
        Param<std::string>(pnh_, "image_transport", "raw"),
        ros::TransportHints(),
        pnh_);
    image_sub_ = it_.subscribe("image",
                               static_cast<uint32_t>(queue),
                               &ArtisNode::OnImage,
                               this,
                               hints);
    ROS_INFO(
        "artis_ros: %s reference of %d frames, %zu actions; listening on %s",
        online::OnlineMethodToString(o.method).c_str(),
        recognizer_->reference_frames(),
        recognizer_->actions().size(),
        image_sub_.getTopic().c_str());
  }

 private:
  void OnImage(const sensor_msgs::ImageConstPtr& image) {
    const auto received = std::chrono::steady_clock::now();
    cv_bridge::CvImageConstPtr cv;
    try {
      cv = cv_bridge::toCvShare(image, "bgr8");
    } catch (const cv_bridge::Exception& e) {
      ROS_ERROR_THROTTLE(
          5.0, "artis_ros: cannot convert the image: %s", e.what());
      return;
    }
    artis::online::Estimate e;
    try {
      e = recognizer_->Push(cv->image, image->header.stamp.toSec());
    } catch (const std::exception& ex) {
      ROS_ERROR_THROTTLE(5.0, "artis_ros: %s", ex.what());
      return;
    }
    artis_msgs::Estimate msg;
    msg.header = image->header;
    msg.frame = e.frame;
    msg.ref_frame = e.ref_frame;
    msg.score = e.score;
    msg.confidence = e.confidence;
    msg.announced = e.announced;
    msg.action = e.action;
    msg.action_id = e.action_id;
    msg.segment = e.segment;
    msg.next_action = e.next_action;
    msg.next_action_id = e.next_action_id;
    msg.progress = e.progress;
    msg.speed = e.speed;
    msg.frames_to_next = e.frames_to_next;
    msg.seconds_to_next = e.seconds_to_next;
    msg.action_probabilities.assign(e.action_probabilities.begin(),
                                    e.action_probabilities.end());
    msg.fixed_lag = e.fixed_lag;
    msg.lagged_frame = e.lagged_frame;
    msg.lagged_action = e.lagged_action;
    msg.lagged_action_id = e.lagged_action_id;
    msg.lagged_probability = e.lagged_probability;
    msg.lagged_confidence = e.lagged_confidence;
    msg.latency_ms = std::chrono::duration<double, std::milli>(
                         std::chrono::steady_clock::now() - received)
                         .count();
    estimate_pub_.publish(msg);

    // The overlay is drawn only while someone subscribes (its strip then
    // starts from the first frame drawn).
    if (overlay_pub_.getNumSubscribers() == 0) return;
    if (!ref_frames_ && !ref_video_.empty()) ref_frames_.emplace(ref_video_);
    const cv::Mat ref = ref_frames_ ? ref_frames_->Get(e.ref_frame) : cv::Mat();
    cv_bridge::CvImage out(
        image->header, "bgr8", renderer_->Render(cv->image, ref, e));
    overlay_pub_.publish(out.toImageMsg());
  }

  ros::NodeHandle nh_, pnh_;
  image_transport::ImageTransport it_, pit_;
  image_transport::Subscriber image_sub_;
  image_transport::Publisher overlay_pub_;
  ros::Publisher estimate_pub_, actions_pub_;
  std::unique_ptr<artis::online::OnlineRecognizer> recognizer_;
  std::optional<artis::online::OverlayRenderer> renderer_;
  std::optional<artis::online::ReferenceFrames> ref_frames_;
  std::string ref_video_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "artis_ros");
  try {
    ArtisNode node{ros::NodeHandle(), ros::NodeHandle("~")};
    ros::spin();
  } catch (const std::exception& e) {
    // On stderr itself too: rosconsole printed nothing here (a missing
    // ~reference, an unknown ~track/ key) on Debian 12's ROS.
    std::fprintf(stderr, "artis_ros: error: %s\n", e.what());
    ROS_FATAL("%s", e.what());
    return 1;
  }
  return 0;
}
