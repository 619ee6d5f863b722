"""
ARTiS: one-shot action recognition in task space (C++ core).
"""
from __future__ import annotations
import numpy
import typing
__all__: list[str] = ['CalibrationOptions', 'CalibrationResult', 'CausalTemporalConsistency', 'ClassCoverageOptions', 'ClassCoverageResult', 'ClassStepScore', 'CnnFeatureOptions', 'ContrastEnhancementOptions', 'CosineSimilarityOptions', 'CoverageArea', 'CoverageCounts', 'CoverageSummary', 'DifferenceMatrixOptions', 'EvaluateOptions', 'EvaluationFeatureOptions', 'EvaluationPlan', 'EvaluationReport', 'ExtractorOptions', 'FeatureExtractor', 'FhdofMatchOptions', 'FhdofOptions', 'FrameEmissionOptions', 'FrameEvaluationOptions', 'FrameEvaluationResult', 'HandCropOptions', 'HandFeatureOptions', 'HandMotionOptions', 'HofMbhOptions', 'IoError', 'LINEAR_BASELINE', 'MatcherOptions', 'NO_MATCH', 'OnlineRecognizer', 'OnlineRecognizerOptions', 'OverlayRenderer', 'PipelineOptions', 'RANDOM_BASELINE', 'RandomBaselineOptions', 'RankPoolingOptions', 'SeqslamBaselineOptions', 'SeqslamDescriptorOptions', 'SeqslamSearchOptions', 'StackOptions', 'StepAccuracyResult', 'StepTrackerOptions', 'SyntheticTaskOptions', 'TemporalConsistencyOptions', 'TpdfMatchOptions', 'TransitionParams', 'VideoSource', 'VideoSourceOptions', 'action_correctness', 'approximate_rank_pooling_weights', 'blas_info', 'cnn_features', 'cnn_layers', 'cosine_similarity', 'coverage_areas', 'detect_keypoints', 'detect_surf', 'difference_matrix', 'enhance_contrast', 'evaluate_anticipation', 'evaluate_calibration', 'evaluate_class_coverage', 'evaluate_frames', 'evaluate_step_accuracy', 'extract_features', 'feature_histogram', 'feature_method_for', 'feature_methods', 'frame_actions', 'generate_task', 'have_opencv_surf', 'library_version', 'linear_time_warp_matches', 'list_images', 'load_features', 'load_task', 'match_sequences', 'matcher_options', 'model_dir', 'plan_evaluation', 'random_matches', 'rank_pool', 'rank_pool_preprocess', 'rank_pool_sequence', 'rank_svr', 'read_actions', 'read_labels', 'reduce_evaluation', 'render_synthetic_frames', 'resolve_model_path', 'run_evaluation', 'run_extraction_task', 'run_pair_task', 'save_features', 'seqslam_baseline', 'seqslam_descriptor', 'seqslam_search', 'summarize_class_coverage', 'synthetic_task_actions', 'synthetic_tasks', 'temporal_consistency_search', 'track_matches', 'track_sequence', 'write_labels']
class IoError(OSError):
    pass
class VideoSourceOptions:
    """
    Options of VideoSource (working size, range, stride, gray; the --video.* flags).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> VideoSourceOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> VideoSourceOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> VideoSourceOptions:
        ...
    def __eq__(self, arg0: VideoSourceOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def allow_truncated(self) -> typing.Any:
        """
        read what a truncated video holds instead of failing
        """
    @allow_truncated.setter
    def allow_truncated(self, arg1: typing.Any) -> None:
        ...
    @property
    def end_frame(self) -> typing.Any:
        """
        one past the last frame; -1 = to the end
        """
    @end_frame.setter
    def end_frame(self, arg1: typing.Any) -> None:
        ...
    @property
    def grayscale(self) -> typing.Any:
        """
        convert frames to 8-bit gray
        """
    @grayscale.setter
    def grayscale(self, arg1: typing.Any) -> None:
        ...
    @property
    def height(self) -> typing.Any:
        """
        working height in pixels (0 = native, or the aspect ratio)
        """
    @height.setter
    def height(self, arg1: typing.Any) -> None:
        ...
    @property
    def start_frame(self) -> typing.Any:
        """
        first frame (the source's own numbering)
        """
    @start_frame.setter
    def start_frame(self, arg1: typing.Any) -> None:
        ...
    @property
    def stride(self) -> typing.Any:
        """
        use every stride-th frame from start_frame on
        """
    @stride.setter
    def stride(self, arg1: typing.Any) -> None:
        ...
    @property
    def width(self) -> typing.Any:
        """
        working width in pixels (0 = native, or the aspect ratio)
        """
    @width.setter
    def width(self, arg1: typing.Any) -> None:
        ...
class VideoSource:
    """
    Streams frames (numpy uint8, BGR or gray) from a video file, an image folder, a clip list (.txt or a list of paths) or a camera ('cam:N'). Iterate it to get frames one at a time.
    """
    def __init__(self, source: typing.Any, width: int = 0, height: int = 0, start_frame: int = 0, end_frame: int = -1, stride: int = 1, grayscale: bool = False, allow_truncated: bool = False) -> None:
        ...
    def __iter__(self) -> VideoSource:
        ...
    def __len__(self) -> int:
        ...
    def __next__(self) -> typing.Any:
        ...
    def read(self) -> typing.Any:
        """
        Next frame as a numpy array, or None at the end.
        """
    @property
    def description(self) -> str:
        ...
    @property
    def fps(self) -> float:
        ...
    @property
    def frame_count(self) -> int:
        """
        Frames this source will return (-1 for cameras).
        """
    @property
    def frame_size(self) -> tuple:
        ...
    @property
    def index(self) -> int:
        """
        Source index of the frame last returned.
        """
    @property
    def native_size(self) -> tuple:
        ...
class SyntheticTaskOptions:
    """
    Options of the synthetic task generator (all fields).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def check(self) -> tuple:
        """
        (ok, message) of the option checks.
        """
    @property
    def camera_offset(self) -> float:
        """
        Largest camera offset (bench units).
        """
    @camera_offset.setter
    def camera_offset(self, arg0: float) -> None:
        ...
    @property
    def codec(self) -> str:
        """
        FourCC: mp4v (.mp4) or MJPG (.avi).
        """
    @codec.setter
    def codec(self, arg0: str) -> None:
        ...
    @property
    def duration_jitter(self) -> float:
        """
        Per-step duration variation (+-).
        """
    @duration_jitter.setter
    def duration_jitter(self, arg0: float) -> None:
        ...
    @property
    def fps(self) -> float:
        """
        Frames per second.
        """
    @fps.setter
    def fps(self, arg0: float) -> None:
        ...
    @property
    def height(self) -> int:
        """
        Frame height (even, <= 1080).
        """
    @height.setter
    def height(self, arg0: int) -> None:
        ...
    @property
    def lighting(self) -> float:
        """
        Largest lighting change.
        """
    @lighting.setter
    def lighting(self, arg0: float) -> None:
        ...
    @property
    def max_gap_frames(self) -> int:
        """
        Longest unlabelled idle gap.
        """
    @max_gap_frames.setter
    def max_gap_frames(self, arg0: int) -> None:
        ...
    @property
    def max_speed(self) -> float:
        """
        Fastest person speed factor.
        """
    @max_speed.setter
    def max_speed(self, arg0: float) -> None:
        ...
    @property
    def max_step_frames(self) -> int:
        """
        Longest nominal step (frames).
        """
    @max_step_frames.setter
    def max_step_frames(self, arg0: int) -> None:
        ...
    @property
    def min_gap_frames(self) -> int:
        """
        Shortest unlabelled idle gap.
        """
    @min_gap_frames.setter
    def min_gap_frames(self, arg0: int) -> None:
        ...
    @property
    def min_speed(self) -> float:
        """
        Slowest person speed factor.
        """
    @min_speed.setter
    def min_speed(self, arg0: float) -> None:
        ...
    @property
    def min_step_frames(self) -> int:
        """
        Shortest nominal step (frames).
        """
    @min_step_frames.setter
    def min_step_frames(self, arg0: int) -> None:
        ...
    @property
    def noise(self) -> float:
        """
        Largest sensor noise std (grey levels).
        """
    @noise.setter
    def noise(self, arg0: float) -> None:
        ...
    @property
    def persons(self) -> int:
        """
        Distinct persons; run i by person i % persons.
        """
    @persons.setter
    def persons(self, arg0: int) -> None:
        ...
    @property
    def random_orders(self) -> bool:
        """
        Random macro orders for runs > 0.
        """
    @random_orders.setter
    def random_orders(self, arg0: bool) -> None:
        ...
    @property
    def runs(self) -> int:
        """
        Number of runs; run00 is the reference.
        """
    @runs.setter
    def runs(self, arg0: int) -> None:
        ...
    @property
    def seed(self) -> int:
        """
        Seed of every random choice.
        """
    @seed.setter
    def seed(self, arg0: int) -> None:
        ...
    @property
    def shoulder_offset(self) -> float:
        """
        Largest shoulder offset.
        """
    @shoulder_offset.setter
    def shoulder_offset(self, arg0: float) -> None:
        ...
    @property
    def task(self) -> str:
        """
        Built-in task name (synthetic_tasks()).
        """
    @task.setter
    def task(self, arg0: str) -> None:
        ...
    @property
    def time_warp(self) -> float:
        """
        Largest per-step time warp (< 0.9).
        """
    @time_warp.setter
    def time_warp(self, arg0: float) -> None:
        ...
    @property
    def tremor(self) -> float:
        """
        Largest hand tremor (bench units).
        """
    @tremor.setter
    def tremor(self, arg0: float) -> None:
        ...
    @property
    def verify(self) -> bool:
        """
        Read written videos back and check frame counts.
        """
    @verify.setter
    def verify(self, arg0: bool) -> None:
        ...
    @property
    def width(self) -> int:
        """
        Frame width (even, <= 1920).
        """
    @width.setter
    def width(self, arg0: int) -> None:
        ...
class FeatureExtractor:
    """
    Streaming per-frame features: push(frame) returns one descriptor (float32, dim) per frame; the first FHDOF frame is all zeros.
    """
    def __init__(self, method: str = 'fhdof', **kwargs) -> None:
        """
        FeatureExtractor(method='fhdof', **options); options as in extract_features.
        """
    def __repr__(self) -> str:
        ...
    def push(self, frame: numpy.ndarray) -> numpy.ndarray[numpy.float32]:
        """
        Feeds the next frame (uint8 H x W gray or H x W x 3 BGR); returns its descriptor.
        """
    def reset(self) -> None:
        """
        Starts a new sequence (the next frame is a first frame).
        """
    @property
    def dim(self) -> int:
        """
        Descriptor length.
        """
    @property
    def grid(self) -> tuple:
        """
        (grid_cols, grid_rows); (0, 0) when not grid-shaped.
        """
    @property
    def method(self) -> str:
        """
        Method name.
        """
    @property
    def options(self) -> typing.Any:
        """
        All options in effect (dict).
        """
class CnnFeatureOptions:
    """
    How frames become CNN features through cv::dnn (defaults: the embedded EfficientNet-Lite0, its global-average-pool layer, RGB, (x - 127) / 128, centre crop 224 x 224). Input value = scale * (pixel - mean[c]) / std[c] (the --features.cnn.* flags).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> CnnFeatureOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    @staticmethod
    def lite0() -> CnnFeatureOptions:
        """
        Preset of the embedded Lite0.
        """
    @staticmethod
    def resnet152_caffe(caffemodel: str = 'ResNet-152-model.caffemodel', prototxt: str = 'ResNet-152-deploy.prototxt') -> CnnFeatureOptions:
        """
        Preset of the paper's Caffe ResNet-152 (BGR, mean subtraction, pool5).
        """
    @staticmethod
    def resnet152_torchvision(model_path: str = 'resnet152.onnx') -> CnnFeatureOptions:
        """
        Preset of ResNet-152 exported from torchvision weights (layer pool5).
        """
    def __copy__(self) -> CnnFeatureOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> CnnFeatureOptions:
        ...
    def __eq__(self, arg0: CnnFeatureOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def backend(self) -> typing.Any:
        """
        cv::dnn backend: opencv, default, openvino, cuda, vkcom
        """
    @backend.setter
    def backend(self, arg1: typing.Any) -> None:
        ...
    @property
    def batch_size(self) -> typing.Any:
        """
        frames per forward pass
        """
    @batch_size.setter
    def batch_size(self, arg1: typing.Any) -> None:
        ...
    @property
    def center_crop(self) -> typing.Any:
        """
        resize the shorter side and centre-crop (ImageNet evaluation); false: resize the whole frame
        """
    @center_crop.setter
    def center_crop(self, arg1: typing.Any) -> None:
        ...
    @property
    def config_path(self) -> typing.Any:
        """
        network description where the framework needs one (.prototxt, .pbtxt, .cfg)
        """
    @config_path.setter
    def config_path(self, arg1: typing.Any) -> None:
        ...
    @property
    def convolution(self) -> typing.Any:
        """
        convolution arithmetic: opencv, blas (OpenBLAS sgemm), auto
        """
    @convolution.setter
    def convolution(self, arg1: typing.Any) -> None:
        ...
    @property
    def extra_layer(self) -> typing.Any:
        """
        a second layer of the same forward pass, pooled on extra_pool_grids and appended (each part L2-normalised, weight 1/2); empty: none
        """
    @extra_layer.setter
    def extra_layer(self, arg1: typing.Any) -> None:
        ...
    @property
    def extra_pool_grids(self) -> typing.Any:
        """
        pooling grids of extra_layer (e.g. [2]: 2 x 2 cells); with extra_layer
        """
    @extra_pool_grids.setter
    def extra_pool_grids(self, arg1: typing.Any) -> None:
        ...
    @property
    def frame_stride(self) -> typing.Any:
        """
        run the network on every k-th frame of a sequence and hold the last descriptor in between (1 = every frame)
        """
    @frame_stride.setter
    def frame_stride(self, arg1: typing.Any) -> None:
        ...
    @property
    def framework(self) -> typing.Any:
        """
        onnx, caffe, tensorflow, darknet, torch, or empty: from the file extensions
        """
    @framework.setter
    def framework(self, arg1: typing.Any) -> None:
        ...
    @property
    def input_height(self) -> typing.Any:
        """
        network input height in pixels (ImageNet: 224)
        """
    @input_height.setter
    def input_height(self, arg1: typing.Any) -> None:
        ...
    @property
    def input_width(self) -> typing.Any:
        """
        network input width in pixels (ImageNet: 224)
        """
    @input_width.setter
    def input_width(self, arg1: typing.Any) -> None:
        ...
    @property
    def mean(self) -> typing.Any:
        """
        per-channel mean subtracted from pixels in [0, 255] (Lite0: 127)
        """
    @mean.setter
    def mean(self, arg1: typing.Any) -> None:
        ...
    @property
    def model_path(self) -> typing.Any:
        """
        network weights: a path or a file name in the model folder; empty: the embedded efficientnet_lite0.onnx
        """
    @model_path.setter
    def model_path(self, arg1: typing.Any) -> None:
        ...
    @property
    def output_layer(self) -> typing.Any:
        """
        layer whose output is the frame feature; empty: the global average pool
        """
    @output_layer.setter
    def output_layer(self, arg1: typing.Any) -> None:
        ...
    @property
    def pool_cell_l2(self) -> typing.Any:
        """
        L2-normalise each cell (each counts equally); with pool_grids
        """
    @pool_cell_l2.setter
    def pool_cell_l2(self, arg1: typing.Any) -> None:
        ...
    @property
    def pool_grids(self) -> typing.Any:
        """
        spatial pooling grids of the feature map (e.g. [2]: 2 x 2 cells); empty: the output layer as it is (global pool)
        """
    @pool_grids.setter
    def pool_grids(self, arg1: typing.Any) -> None:
        ...
    @property
    def pool_p(self) -> typing.Any:
        """
        generalised-mean exponent per cell (1 = average); with pool_grids
        """
    @pool_p.setter
    def pool_p(self, arg1: typing.Any) -> None:
        ...
    @property
    def pool_power(self) -> typing.Any:
        """
        signed power of each pooled value (1 = none, 0.5 = signed sqrt); with pool_grids
        """
    @pool_power.setter
    def pool_power(self, arg1: typing.Any) -> None:
        ...
    @property
    def scale(self) -> typing.Any:
        """
        multiplier after mean subtraction and std division
        """
    @scale.setter
    def scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def std(self) -> typing.Any:
        """
        per-channel std the mean-free pixels are divided by (Lite0: 128)
        """
    @std.setter
    def std(self, arg1: typing.Any) -> None:
        ...
    @property
    def swap_rb(self) -> typing.Any:
        """
        BGR frames to RGB (PyTorch/TensorFlow models; false for Caffe)
        """
    @swap_rb.setter
    def swap_rb(self, arg1: typing.Any) -> None:
        ...
    @property
    def target(self) -> typing.Any:
        """
        cv::dnn target: cpu, opencl, opencl_fp16, cuda, cuda_fp16
        """
    @target.setter
    def target(self, arg1: typing.Any) -> None:
        ...
    @property
    def threads(self) -> typing.Any:
        """
        OpenCV threads (0 = unchanged)
        """
    @threads.setter
    def threads(self, arg1: typing.Any) -> None:
        ...
class DifferenceMatrixOptions:
    """
    Difference matrix (SSD / SAD).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> DifferenceMatrixOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> DifferenceMatrixOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> DifferenceMatrixOptions:
        ...
    def __eq__(self, arg0: DifferenceMatrixOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def block_columns(self) -> typing.Any:
        """
        observation columns per GEMM block
        """
    @block_columns.setter
    def block_columns(self, arg1: typing.Any) -> None:
        ...
    @property
    def gemm(self) -> typing.Any:
        """
        SSD GEMM: OpenBLAS where built with it (auto), eigen, blas (auto, eigen, blas)
        """
    @gemm.setter
    def gemm(self, arg1: typing.Any) -> None:
        ...
    @property
    def metric(self) -> typing.Any:
        """
        ssd = sum of squared differences, sad = absolute (ssd, sad)
        """
    @metric.setter
    def metric(self, arg1: typing.Any) -> None:
        ...
    @property
    def normalisation(self) -> typing.Any:
        """
        divisor of the sums: descriptor dimension, number of reference frames, none (dimension, reference_count, none)
        """
    @normalisation.setter
    def normalisation(self, arg1: typing.Any) -> None:
        ...
    @property
    def num_threads(self) -> typing.Any:
        """
        threads (0 = all)
        """
    @num_threads.setter
    def num_threads(self, arg1: typing.Any) -> None:
        ...
class ContrastEnhancementOptions:
    """
    Contrast enhancement of a matrix.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> ContrastEnhancementOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> ContrastEnhancementOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> ContrastEnhancementOptions:
        ...
    def __eq__(self, arg0: ContrastEnhancementOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def min_relative_std(self) -> typing.Any:
        """
        windows with std below this x the matrix std give 0
        """
    @min_relative_std.setter
    def min_relative_std(self, arg1: typing.Any) -> None:
        ...
    @property
    def mode(self) -> typing.Any:
        """
        square window (paper), its causal variant, or OpenSeqSLAM's 1-D window (square, square_causal, reference_1d)
        """
    @mode.setter
    def mode(self, arg1: typing.Any) -> None:
        ...
    @property
    def num_threads(self) -> typing.Any:
        """
        threads (0 = all)
        """
    @num_threads.setter
    def num_threads(self, arg1: typing.Any) -> None:
        ...
    @property
    def subtract_min(self) -> typing.Any:
        """
        shift the result to be >= 0 (OpenSeqSLAM)
        """
    @subtract_min.setter
    def subtract_min(self, arg1: typing.Any) -> None:
        ...
    @property
    def window(self) -> typing.Any:
        """
        window size w (paper/OpenSeqSLAM: 10)
        """
    @window.setter
    def window(self, arg1: typing.Any) -> None:
        ...
class SeqslamSearchOptions:
    """
    SeqSLAM trajectory search.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> SeqslamSearchOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> SeqslamSearchOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> SeqslamSearchOptions:
        ...
    def __eq__(self, arg0: SeqslamSearchOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def ds(self) -> typing.Any:
        """
        trajectory length in observation frames (OpenSeqSLAM: 10)
        """
    @ds.setter
    def ds(self, arg1: typing.Any) -> None:
        ...
    @property
    def exclusion_end_inclusive(self) -> typing.Any:
        """
        exclusion window [m-R/2, m+R/2] inclusive (Matlab) or [m-R/2, m+R/2)
        """
    @exclusion_end_inclusive.setter
    def exclusion_end_inclusive(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_ratio(self) -> typing.Any:
        """
        accept a match when best/second-best <= this
        """
    @max_ratio.setter
    def max_ratio(self, arg1: typing.Any) -> None:
        ...
    @property
    def num_threads(self) -> typing.Any:
        """
        threads (0 = all)
        """
    @num_threads.setter
    def num_threads(self, arg1: typing.Any) -> None:
        ...
    @property
    def placement(self) -> typing.Any:
        """
        trajectory centred on the frame (needs future frames) or ending at it (centred, trailing)
        """
    @placement.setter
    def placement(self, arg1: typing.Any) -> None:
        ...
    @property
    def rwindow(self) -> typing.Any:
        """
        uniqueness exclusion window around the best match (10)
        """
    @rwindow.setter
    def rwindow(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_aware_index(self) -> typing.Any:
        """
        report the trajectory's row at the frame instead of start + ds/2
        """
    @velocity_aware_index.setter
    def velocity_aware_index(self, arg1: typing.Any) -> None:
        ...
    @property
    def vmax(self) -> typing.Any:
        """
        fastest trajectory velocity (1.2)
        """
    @vmax.setter
    def vmax(self, arg1: typing.Any) -> None:
        ...
    @property
    def vmin(self) -> typing.Any:
        """
        slowest trajectory velocity (0.8)
        """
    @vmin.setter
    def vmin(self, arg1: typing.Any) -> None:
        ...
    @property
    def vstep(self) -> typing.Any:
        """
        velocity step (0.1)
        """
    @vstep.setter
    def vstep(self, arg1: typing.Any) -> None:
        ...
class RankPoolingOptions:
    """
    Temporal rank pooling (VideoDarwin).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> RankPoolingOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> RankPoolingOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> RankPoolingOptions:
        ...
    def __eq__(self, arg0: RankPoolingOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def C(self) -> typing.Any:
        """
        SVR cost C (VideoDarwin: 1)
        """
    @C.setter
    def C(self, arg1: typing.Any) -> None:
        ...
    @property
    def approximate_input(self) -> typing.Any:
        """
        input of the approximate pooling (raw_frames, preprocessed)
        """
    @approximate_input.setter
    def approximate_input(self, arg1: typing.Any) -> None:
        ...
    @property
    def ceres_interface(self) -> typing.Any:
        """
        Ceres entry point (tiny_solver, solve)
        """
    @ceres_interface.setter
    def ceres_interface(self, arg1: typing.Any) -> None:
        ...
    @property
    def epsilon(self) -> typing.Any:
        """
        epsilon-insensitive tube (0.1)
        """
    @epsilon.setter
    def epsilon(self, arg1: typing.Any) -> None:
        ...
    @property
    def include_last_window(self) -> typing.Any:
        """
        n-W+1 windows instead of n-W
        """
    @include_last_window.setter
    def include_last_window(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_iterations(self) -> typing.Any:
        """
        solver iteration limit
        """
    @max_iterations.setter
    def max_iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def nonlinearity(self) -> typing.Any:
        """
        on the time-varying means (ssr, none, tanh, root_expand)
        """
    @nonlinearity.setter
    def nonlinearity(self, arg1: typing.Any) -> None:
        ...
    @property
    def num_threads(self) -> typing.Any:
        """
        threads (0 = all)
        """
    @num_threads.setter
    def num_threads(self, arg1: typing.Any) -> None:
        ...
    @property
    def reverse(self) -> typing.Any:
        """
        also pool the reversed window and concatenate
        """
    @reverse.setter
    def reverse(self, arg1: typing.Any) -> None:
        ...
    @property
    def solve_in_span(self) -> typing.Any:
        """
        solve in the span of the window (exact, fast)
        """
    @solve_in_span.setter
    def solve_in_span(self, arg1: typing.Any) -> None:
        ...
    @property
    def solver(self) -> typing.Any:
        """
        exact SVR with Ceres or Bilen's approximation (ceres, approximate)
        """
    @solver.setter
    def solver(self, arg1: typing.Any) -> None:
        ...
    @property
    def stride(self) -> typing.Any:
        """
        step between window starts
        """
    @stride.setter
    def stride(self, arg1: typing.Any) -> None:
        ...
    @property
    def tolerance(self) -> typing.Any:
        """
        solver gradient tolerance
        """
    @tolerance.setter
    def tolerance(self, arg1: typing.Any) -> None:
        ...
    @property
    def warm_start(self) -> typing.Any:
        """
        start each solve from the previous window's
        """
    @warm_start.setter
    def warm_start(self, arg1: typing.Any) -> None:
        ...
    @property
    def window(self) -> typing.Any:
        """
        pooling window W in frames
        """
    @window.setter
    def window(self, arg1: typing.Any) -> None:
        ...
class CosineSimilarityOptions:
    """
    Cosine similarity and its threshold.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> CosineSimilarityOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> CosineSimilarityOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> CosineSimilarityOptions:
        ...
    def __eq__(self, arg0: CosineSimilarityOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def below_threshold_value(self) -> typing.Any:
        """
        value of cells below T
        """
    @below_threshold_value.setter
    def below_threshold_value(self, arg1: typing.Any) -> None:
        ...
    @property
    def k(self) -> typing.Any:
        """
        threshold T = mean + k std (paper: 0.5)
        """
    @k.setter
    def k(self, arg1: typing.Any) -> None:
        ...
    @property
    def keep_similarity(self) -> typing.Any:
        """
        also keep the unthresholded matrix
        """
    @keep_similarity.setter
    def keep_similarity(self, arg1: typing.Any) -> None:
        ...
    @property
    def normalize(self) -> typing.Any:
        """
        L2-normalise features first (paper)
        """
    @normalize.setter
    def normalize(self, arg1: typing.Any) -> None:
        ...
    @property
    def population_std(self) -> typing.Any:
        """
        std with N instead of N-1
        """
    @population_std.setter
    def population_std(self, arg1: typing.Any) -> None:
        ...
    @property
    def scope(self) -> typing.Any:
        """
        one threshold for the matrix (paper), per row or column (global, per_row, per_column)
        """
    @scope.setter
    def scope(self, arg1: typing.Any) -> None:
        ...
class TemporalConsistencyOptions:
    """
    TPDF temporal-consistency search.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> TemporalConsistencyOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> TemporalConsistencyOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> TemporalConsistencyOptions:
        ...
    def __eq__(self, arg0: TemporalConsistencyOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def fill_gaps(self) -> typing.Any:
        """
        interpolate the reference frame over bridged gaps
        """
    @fill_gaps.setter
    def fill_gaps(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_obs_step(self) -> typing.Any:
        """
        largest observation step inside a chain
        """
    @max_obs_step.setter
    def max_obs_step(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_ref_step(self) -> typing.Any:
        """
        largest reference step inside a chain
        """
    @max_ref_step.setter
    def max_ref_step(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_chain_length(self) -> typing.Any:
        """
        shorter chains are dropped
        """
    @min_chain_length.setter
    def min_chain_length(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_ref_step(self) -> typing.Any:
        """
        smallest reference step (0 = the paper's literal rule)
        """
    @min_ref_step.setter
    def min_ref_step(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_similarity(self) -> typing.Any:
        """
        extra floor on the similarity of chain nodes
        """
    @min_similarity.setter
    def min_similarity(self, arg1: typing.Any) -> None:
        ...
    @property
    def node_reward(self) -> typing.Any:
        """
        score of each chain node beyond its similarity
        """
    @node_reward.setter
    def node_reward(self, arg1: typing.Any) -> None:
        ...
class FrameEmissionOptions:
    """
    Step tracker: emission model.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> FrameEmissionOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> FrameEmissionOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> FrameEmissionOptions:
        ...
    def __eq__(self, arg0: FrameEmissionOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def beta(self) -> typing.Any:
        """
        log-likelihood = beta * z (inverse temperature)
        """
    @beta.setter
    def beta(self, arg1: typing.Any) -> None:
        ...
    @property
    def blocks(self) -> typing.Any:
        """
        sizes of concatenated descriptor blocks, L2-normalised each (empty: one)
        """
    @blocks.setter
    def blocks(self, arg1: typing.Any) -> None:
        ...
    @property
    def centre(self) -> typing.Any:
        """
        subtract the reference mean
        """
    @centre.setter
    def centre(self, arg1: typing.Any) -> None:
        ...
    @property
    def hub_exclusion(self) -> typing.Any:
        """
        hub removal: reference frames |i - j| <= this are not neighbours
        """
    @hub_exclusion.setter
    def hub_exclusion(self, arg1: typing.Any) -> None:
        ...
    @property
    def hub_k(self) -> typing.Any:
        """
        CSLS hub removal: neighbours (0 = off)
        """
    @hub_k.setter
    def hub_k(self, arg1: typing.Any) -> None:
        ...
    @property
    def hub_weight(self) -> typing.Any:
        """
        hub removal weight
        """
    @hub_weight.setter
    def hub_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def impute_blocks(self) -> typing.Any:
        """
        sizes of stored blocks (summing to d; empty = off) that may be missing: an all-zero block is replaced by its mean over the frames that have it (reference; observation: causal running mean)
        """
    @impute_blocks.setter
    def impute_blocks(self, arg1: typing.Any) -> None:
        ...
    @property
    def impute_from_features(self) -> typing.Any:
        """
        where impute_blocks is empty, the feature method's own blocks that can be missing (the hand methods' slots)
        """
    @impute_from_features.setter
    def impute_from_features(self, arg1: typing.Any) -> None:
        ...
    @property
    def none_z(self) -> typing.Any:
        """
        constant z of the none state (drop cost)
        """
    @none_z.setter
    def none_z(self, arg1: typing.Any) -> None:
        ...
    @property
    def obs_mean_frames(self) -> typing.Any:
        """
        centre the observation on its own causal running mean (0 = off)
        """
    @obs_mean_frames.setter
    def obs_mean_frames(self, arg1: typing.Any) -> None:
        ...
    @property
    def obs_mean_prior(self) -> typing.Any:
        """
        running observation mean: the reference mean counts as this many frames
        """
    @obs_mean_prior.setter
    def obs_mean_prior(self, arg1: typing.Any) -> None:
        ...
    @property
    def reference_precision(self) -> typing.Any:
        """
        storage of the normalised reference for the per-frame GEMV (float16: half the memory traffic) (float32, float16)
        """
    @reference_precision.setter
    def reference_precision(self, arg1: typing.Any) -> None:
        ...
    @property
    def smooth_window(self) -> typing.Any:
        """
        causal mean of the z of the last frames (1 = off)
        """
    @smooth_window.setter
    def smooth_window(self, arg1: typing.Any) -> None:
        ...
    @property
    def whiten(self) -> typing.Any:
        """
        within-class whitening fitted on the labelled reference: weight of its within-class scatter against the mean variance (0 = off)
        """
    @whiten.setter
    def whiten(self, arg1: typing.Any) -> None:
        ...
    @property
    def whiten_rank(self) -> typing.Any:
        """
        within-class whitening: the largest within-class directions kept
        """
    @whiten_rank.setter
    def whiten_rank(self, arg1: typing.Any) -> None:
        ...
    @property
    def whiten_target(self) -> typing.Any:
        """
        within-class whitening applied to: segments (the tracker's segment pooling only; the frame term stays plain), all (every z) (all, segments)
        """
    @whiten_target.setter
    def whiten_target(self, arg1: typing.Any) -> None:
        ...
    @property
    def zscore(self) -> typing.Any:
        """
        z-scoring: over the frame's column, per reference row, none (column, row, none)
        """
    @zscore.setter
    def zscore(self, arg1: typing.Any) -> None:
        ...
class TransitionParams:
    """
    Step tracker: transition model.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> TransitionParams:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> TransitionParams:
        ...
    def __deepcopy__(self, arg0: dict) -> TransitionParams:
        ...
    def __eq__(self, arg0: TransitionParams) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def advance1(self) -> typing.Any:
        """
        weight of advancing 1 reference frame
        """
    @advance1.setter
    def advance1(self, arg1: typing.Any) -> None:
        ...
    @property
    def advance2(self) -> typing.Any:
        """
        weight of advancing 2 reference frames
        """
    @advance2.setter
    def advance2(self, arg1: typing.Any) -> None:
        ...
    @property
    def advance3(self) -> typing.Any:
        """
        weight of advancing 3 reference frames
        """
    @advance3.setter
    def advance3(self, arg1: typing.Any) -> None:
        ...
    @property
    def jump(self) -> typing.Any:
        """
        probability per frame of a jump
        """
    @jump.setter
    def jump(self, arg1: typing.Any) -> None:
        ...
    @property
    def none_enter(self) -> typing.Any:
        """
        probability per frame of entering none
        """
    @none_enter.setter
    def none_enter(self, arg1: typing.Any) -> None:
        ...
    @property
    def none_stay(self) -> typing.Any:
        """
        probability per frame of staying in none
        """
    @none_stay.setter
    def none_stay(self, arg1: typing.Any) -> None:
        ...
    @property
    def stay(self) -> typing.Any:
        """
        weight of staying on the reference frame
        """
    @stay.setter
    def stay(self, arg1: typing.Any) -> None:
        ...
class StepTrackerOptions:
    """
    The step tracker (docs/TRACKER.md).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> StepTrackerOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> StepTrackerOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> StepTrackerOptions:
        ...
    def __eq__(self, arg0: StepTrackerOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def agreement_frames(self) -> typing.Any:
        """
        agreement confidence: time constant of the running mean (frames)
        """
    @agreement_frames.setter
    def agreement_frames(self, arg1: typing.Any) -> None:
        ...
    @property
    def announce_in_gaps(self) -> typing.Any:
        """
        while the reference's unlabelled frames before a segment lead, hold the current action and announce that segment's
        """
    @announce_in_gaps.setter
    def announce_in_gaps(self, arg1: typing.Any) -> None:
        ...
    @property
    def confidence(self) -> typing.Any:
        """
        confidence: the action posterior, or it times the running agreement of the frame's own evidence with the current action (posterior, agreement)
        """
    @confidence.setter
    def confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def done_fraction(self) -> typing.Any:
        """
        a segment is done once its summed posterior reaches this x its length
        """
    @done_fraction.setter
    def done_fraction(self, arg1: typing.Any) -> None:
        ...
    @property
    def emission(self) -> FrameEmissionOptions:
        """
        the emission options
        """
    @emission.setter
    def emission(self, arg1: FrameEmissionOptions) -> None:
        ...
    @property
    def fixed_lag(self) -> typing.Any:
        """
        also report the action of the frame this many frames back, smoothed over the frames since (0 = off)
        """
    @fixed_lag.setter
    def fixed_lag(self, arg1: typing.Any) -> None:
        ...
    @property
    def fps(self) -> typing.Any:
        """
        observation frame rate for seconds
        """
    @fps.setter
    def fps(self, arg1: typing.Any) -> None:
        ...
    @property
    def hold_on_none(self) -> typing.Any:
        """
        keep the last action while none leads
        """
    @hold_on_none.setter
    def hold_on_none(self, arg1: typing.Any) -> None:
        ...
    @property
    def hysteresis(self) -> typing.Any:
        """
        frames a new action must lead
        """
    @hysteresis.setter
    def hysteresis(self, arg1: typing.Any) -> None:
        ...
    @property
    def jump_done_weight(self) -> typing.Any:
        """
        weight of a done segment's start against 1 for a pending one
        """
    @jump_done_weight.setter
    def jump_done_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def jump_order_decay(self) -> typing.Any:
        """
        landing weight per reference segment between the current one and a jump's target (1 = off)
        """
    @jump_order_decay.setter
    def jump_order_decay(self, arg1: typing.Any) -> None:
        ...
    @property
    def jump_spread(self) -> typing.Any:
        """
        jumps land on the first frames of a segment
        """
    @jump_spread.setter
    def jump_spread(self, arg1: typing.Any) -> None:
        ...
    @property
    def jump_uniform(self) -> typing.Any:
        """
        fraction of the jump mass spread over all reference frames
        """
    @jump_uniform.setter
    def jump_uniform(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_tempo(self) -> typing.Any:
        """
        tempo clamp (reference frames per frame)
        """
    @max_tempo.setter
    def max_tempo(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_tempo(self) -> typing.Any:
        """
        tempo clamp (reference frames per frame)
        """
    @min_tempo.setter
    def min_tempo(self, arg1: typing.Any) -> None:
        ...
    @property
    def next_hysteresis(self) -> typing.Any:
        """
        frames a new current segment must hold before the next action is taken from it
        """
    @next_hysteresis.setter
    def next_hysteresis(self, arg1: typing.Any) -> None:
        ...
    @property
    def next_order_decay(self) -> typing.Any:
        """
        order_prior: weight per reference segment between the current one and a candidate
        """
    @next_order_decay.setter
    def next_order_decay(self, arg1: typing.Any) -> None:
        ...
    @property
    def next_rule(self) -> typing.Any:
        """
        next action: first pending, first pending after the current one, or the reference-order prior over the posterior (first_pending, after_current, order_prior)
        """
    @next_rule.setter
    def next_rule(self, arg1: typing.Any) -> None:
        ...
    @property
    def offline_path(self) -> typing.Any:
        """
        off-line path: Viterbi, smoothed posterior mode, or the filter (viterbi, posterior, filtered)
        """
    @offline_path.setter
    def offline_path(self, arg1: typing.Any) -> None:
        ...
    @property
    def segment_exit_landing(self) -> typing.Any:
        """
        fraction of the moves past a reference segment's end that land like a jump (0 = off: the reference order continues)
        """
    @segment_exit_landing.setter
    def segment_exit_landing(self, arg1: typing.Any) -> None:
        ...
    @property
    def segment_pool_frame_weight(self) -> typing.Any:
        """
        weight of the frame's own z beside the segment-pooled one
        """
    @segment_pool_frame_weight.setter
    def segment_pool_frame_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def segment_pool_top(self) -> typing.Any:
        """
        segment pooling: mean of this top fraction of the segment's z
        """
    @segment_pool_top.setter
    def segment_pool_top(self, arg1: typing.Any) -> None:
        ...
    @property
    def segment_pool_weight(self) -> typing.Any:
        """
        weight of the segment-pooled z added to each frame's (0 = off)
        """
    @segment_pool_weight.setter
    def segment_pool_weight(self, arg1: typing.Any) -> None:
        ...
    @property
    def tempo_rate(self) -> typing.Any:
        """
        running-mean rate of the tempo
        """
    @tempo_rate.setter
    def tempo_rate(self, arg1: typing.Any) -> None:
        ...
    @property
    def transition(self) -> TransitionParams:
        """
        the transition options
        """
    @transition.setter
    def transition(self, arg1: TransitionParams) -> None:
        ...
class FhdofMatchOptions:
    """
    FHDOF matching (paper III-A).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> FhdofMatchOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> FhdofMatchOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> FhdofMatchOptions:
        ...
    def __eq__(self, arg0: FhdofMatchOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def difference(self) -> DifferenceMatrixOptions:
        """
        the difference options
        """
    @difference.setter
    def difference(self, arg1: DifferenceMatrixOptions) -> None:
        ...
    @property
    def enhancement(self) -> ContrastEnhancementOptions:
        """
        the enhancement options
        """
    @enhancement.setter
    def enhancement(self, arg1: ContrastEnhancementOptions) -> None:
        ...
    @property
    def search(self) -> SeqslamSearchOptions:
        """
        the search options
        """
    @search.setter
    def search(self, arg1: SeqslamSearchOptions) -> None:
        ...
class SeqslamBaselineOptions:
    """
    SeqSLAM baseline matching stages.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> SeqslamBaselineOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> SeqslamBaselineOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> SeqslamBaselineOptions:
        ...
    def __eq__(self, arg0: SeqslamBaselineOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def difference(self) -> DifferenceMatrixOptions:
        """
        the difference options
        """
    @difference.setter
    def difference(self, arg1: DifferenceMatrixOptions) -> None:
        ...
    @property
    def enhancement(self) -> ContrastEnhancementOptions:
        """
        the enhancement options
        """
    @enhancement.setter
    def enhancement(self, arg1: ContrastEnhancementOptions) -> None:
        ...
    @property
    def search(self) -> SeqslamSearchOptions:
        """
        the search options
        """
    @search.setter
    def search(self, arg1: SeqslamSearchOptions) -> None:
        ...
class TpdfMatchOptions:
    """
    TPDF matching (paper III-B).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> TpdfMatchOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> TpdfMatchOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> TpdfMatchOptions:
        ...
    def __eq__(self, arg0: TpdfMatchOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def anchor(self) -> typing.Any:
        """
        frame a pooled window stands for (centre, end)
        """
    @anchor.setter
    def anchor(self, arg1: typing.Any) -> None:
        ...
    @property
    def consistency(self) -> TemporalConsistencyOptions:
        """
        the consistency options
        """
    @consistency.setter
    def consistency(self, arg1: TemporalConsistencyOptions) -> None:
        ...
    @property
    def pooling(self) -> RankPoolingOptions:
        """
        the pooling options
        """
    @pooling.setter
    def pooling(self, arg1: RankPoolingOptions) -> None:
        ...
    @property
    def similarity(self) -> CosineSimilarityOptions:
        """
        the similarity options
        """
    @similarity.setter
    def similarity(self, arg1: CosineSimilarityOptions) -> None:
        ...
class MatcherOptions:
    """
    Every matcher option (the --fhdof.*, --seqslam.*, --tpdf.*, --track.* flags).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> MatcherOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> MatcherOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> MatcherOptions:
        ...
    def __eq__(self, arg0: MatcherOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def fhdof(self) -> FhdofMatchOptions:
        """
        the fhdof options
        """
    @fhdof.setter
    def fhdof(self, arg1: FhdofMatchOptions) -> None:
        ...
    @property
    def method(self) -> typing.Any:
        """
        matcher (fhdof, seqslam, tpdf, track)
        """
    @method.setter
    def method(self, arg1: typing.Any) -> None:
        ...
    @property
    def seqslam(self) -> SeqslamBaselineOptions:
        """
        the seqslam options
        """
    @seqslam.setter
    def seqslam(self, arg1: SeqslamBaselineOptions) -> None:
        ...
    @property
    def tpdf(self) -> TpdfMatchOptions:
        """
        the tpdf options
        """
    @tpdf.setter
    def tpdf(self, arg1: TpdfMatchOptions) -> None:
        ...
    @property
    def track(self) -> StepTrackerOptions:
        """
        the track options
        """
    @track.setter
    def track(self, arg1: StepTrackerOptions) -> None:
        ...
class FhdofOptions:
    """
    FHDOF frame features (the --features.fhdof.* flags; the keys of a feature file's options).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> FhdofOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> FhdofOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> FhdofOptions:
        ...
    def __eq__(self, arg0: FhdofOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def detector(self) -> typing.Any:
        """
        keypoint detector (paper: surf) (surf, opencv-surf, fast, orb, agast, gftt)
        """
    @detector.setter
    def detector(self, arg1: typing.Any) -> None:
        ...
    @property
    def dis_preset(self) -> typing.Any:
        """
        DIS preset (ultrafast, fast, medium)
        """
    @dis_preset.setter
    def dis_preset(self, arg1: typing.Any) -> None:
        ...
    @property
    def fast_threshold(self) -> typing.Any:
        """
        FAST/AGAST threshold
        """
    @fast_threshold.setter
    def fast_threshold(self, arg1: typing.Any) -> None:
        ...
    @property
    def first_frame(self) -> typing.Any:
        """
        what frame 0 gets: zero, or (batch) frame 1's descriptor (zero, copy_second)
        """
    @first_frame.setter
    def first_frame(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow(self) -> typing.Any:
        """
        dense flow: farneback (paper) or dis (farneback, dis)
        """
    @flow.setter
    def flow(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow_height(self) -> typing.Any:
        """
        flow working height; 0 = aspect ratio
        """
    @flow_height.setter
    def flow_height(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow_width(self) -> typing.Any:
        """
        flow working width; 0 = native (paper)
        """
    @flow_width.setter
    def flow_width(self, arg1: typing.Any) -> None:
        ...
    @property
    def gaussian_window(self) -> typing.Any:
        """
        Farneback Gaussian window
        """
    @gaussian_window.setter
    def gaussian_window(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_cols(self) -> typing.Any:
        """
        grid columns (paper: 64)
        """
    @grid_cols.setter
    def grid_cols(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_resize(self) -> typing.Any:
        """
        flow magnitude to grid: linear (paper) or area (linear, area)
        """
    @grid_resize.setter
    def grid_resize(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_rows(self) -> typing.Any:
        """
        grid rows (paper: 36)
        """
    @grid_rows.setter
    def grid_rows(self, arg1: typing.Any) -> None:
        ...
    @property
    def hessian_threshold(self) -> typing.Any:
        """
        SURF Hessian threshold
        """
    @hessian_threshold.setter
    def hessian_threshold(self, arg1: typing.Any) -> None:
        ...
    @property
    def iterations(self) -> typing.Any:
        """
        Farneback iterations per level
        """
    @iterations.setter
    def iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def levels(self) -> typing.Any:
        """
        Farneback pyramid levels
        """
    @levels.setter
    def levels(self, arg1: typing.Any) -> None:
        ...
    @property
    def magnitude_in_source_pixels(self) -> typing.Any:
        """
        scale flow magnitude to input-frame pixels
        """
    @magnitude_in_source_pixels.setter
    def magnitude_in_source_pixels(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_keypoints(self) -> typing.Any:
        """
        ORB/GFTT keypoint limit
        """
    @max_keypoints.setter
    def max_keypoints(self, arg1: typing.Any) -> None:
        ...
    @property
    def n_octave_layers(self) -> typing.Any:
        """
        SURF layers per octave
        """
    @n_octave_layers.setter
    def n_octave_layers(self, arg1: typing.Any) -> None:
        ...
    @property
    def n_octaves(self) -> typing.Any:
        """
        SURF octaves
        """
    @n_octaves.setter
    def n_octaves(self, arg1: typing.Any) -> None:
        ...
    @property
    def normalize_histogram(self) -> typing.Any:
        """
        histogram cells sum to 1 (paper: raw counts)
        """
    @normalize_histogram.setter
    def normalize_histogram(self, arg1: typing.Any) -> None:
        ...
    @property
    def parallel_stages(self) -> typing.Any:
        """
        detect and compute flow of a frame on two threads
        """
    @parallel_stages.setter
    def parallel_stages(self, arg1: typing.Any) -> None:
        ...
    @property
    def patch_size(self) -> typing.Any:
        """
        cell side in working pixels (paper: 15); working size must be grid x patch; 0 = set grid and working size freely
        """
    @patch_size.setter
    def patch_size(self, arg1: typing.Any) -> None:
        ...
    @property
    def poly_n(self) -> typing.Any:
        """
        Farneback polynomial neighbourhood (5 or 7)
        """
    @poly_n.setter
    def poly_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def poly_sigma(self) -> typing.Any:
        """
        Farneback polynomial sigma
        """
    @poly_sigma.setter
    def poly_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def pyr_scale(self) -> typing.Any:
        """
        Farneback pyramid scale
        """
    @pyr_scale.setter
    def pyr_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def winsize(self) -> typing.Any:
        """
        Farneback window size
        """
    @winsize.setter
    def winsize(self, arg1: typing.Any) -> None:
        ...
    @property
    def working_height(self) -> typing.Any:
        """
        detection working height (paper reading: 540 = 36 x 15 px)
        """
    @working_height.setter
    def working_height(self, arg1: typing.Any) -> None:
        ...
    @property
    def working_width(self) -> typing.Any:
        """
        detection working width (paper reading: 960 = 64 patches of 15 px)
        """
    @working_width.setter
    def working_width(self, arg1: typing.Any) -> None:
        ...
class HofMbhOptions:
    """
    HOF/MBH frame features (--features.hofmbh.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> HofMbhOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> HofMbhOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> HofMbhOptions:
        ...
    def __eq__(self, arg0: HofMbhOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def bins(self) -> typing.Any:
        """
        orientation bins over 360 degrees (IDT: 8)
        """
    @bins.setter
    def bins(self, arg1: typing.Any) -> None:
        ...
    @property
    def dis_preset(self) -> typing.Any:
        """
        DIS preset (ultrafast, fast, medium)
        """
    @dis_preset.setter
    def dis_preset(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow(self) -> typing.Any:
        """
        dense flow: farneback (paper) or dis (farneback, dis)
        """
    @flow.setter
    def flow(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow_height(self) -> typing.Any:
        """
        flow working height; 0 = aspect ratio
        """
    @flow_height.setter
    def flow_height(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow_width(self) -> typing.Any:
        """
        flow working width; 0 = native (paper)
        """
    @flow_width.setter
    def flow_width(self, arg1: typing.Any) -> None:
        ...
    @property
    def frames_per_cell(self) -> typing.Any:
        """
        frame pairs per temporal cell (IDT: 15 / 3 = 5)
        """
    @frames_per_cell.setter
    def frames_per_cell(self, arg1: typing.Any) -> None:
        ...
    @property
    def gaussian_window(self) -> typing.Any:
        """
        Farneback Gaussian window
        """
    @gaussian_window.setter
    def gaussian_window(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_cols(self) -> typing.Any:
        """
        spatial cells across (IDT: 2)
        """
    @grid_cols.setter
    def grid_cols(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_rows(self) -> typing.Any:
        """
        spatial cells down (IDT: 2)
        """
    @grid_rows.setter
    def grid_rows(self, arg1: typing.Any) -> None:
        ...
    @property
    def hof(self) -> typing.Any:
        """
        histogram of flow
        """
    @hof.setter
    def hof(self, arg1: typing.Any) -> None:
        ...
    @property
    def iterations(self) -> typing.Any:
        """
        Farneback iterations per level
        """
    @iterations.setter
    def iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def levels(self) -> typing.Any:
        """
        Farneback pyramid levels
        """
    @levels.setter
    def levels(self, arg1: typing.Any) -> None:
        ...
    @property
    def mbhx(self) -> typing.Any:
        """
        motion boundary histogram of the flow's x component
        """
    @mbhx.setter
    def mbhx(self, arg1: typing.Any) -> None:
        ...
    @property
    def mbhy(self) -> typing.Any:
        """
        motion boundary histogram of the flow's y component
        """
    @mbhy.setter
    def mbhy(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_flow(self) -> typing.Any:
        """
        zero-motion bin threshold in flow pixels (IDT: 0.4)
        """
    @min_flow.setter
    def min_flow(self, arg1: typing.Any) -> None:
        ...
    @property
    def normalization(self) -> typing.Any:
        """
        root_l1 (RootSIFT, IDT), l2 or none (root_l1, l2, none)
        """
    @normalization.setter
    def normalization(self, arg1: typing.Any) -> None:
        ...
    @property
    def num_regions(self) -> typing.Any:
        """
        region slots when regions are pushed (1 = the whole frame)
        """
    @num_regions.setter
    def num_regions(self, arg1: typing.Any) -> None:
        ...
    @property
    def poly_n(self) -> typing.Any:
        """
        Farneback polynomial neighbourhood (5 or 7)
        """
    @poly_n.setter
    def poly_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def poly_sigma(self) -> typing.Any:
        """
        Farneback polynomial sigma
        """
    @poly_sigma.setter
    def poly_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def pyr_scale(self) -> typing.Any:
        """
        Farneback pyramid scale
        """
    @pyr_scale.setter
    def pyr_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def temporal_cells(self) -> typing.Any:
        """
        trailing temporal cells (IDT: 3)
        """
    @temporal_cells.setter
    def temporal_cells(self, arg1: typing.Any) -> None:
        ...
    @property
    def winsize(self) -> typing.Any:
        """
        Farneback window size
        """
    @winsize.setter
    def winsize(self, arg1: typing.Any) -> None:
        ...
class SeqslamDescriptorOptions:
    """
    SeqSLAM baseline descriptor (--features.seqslam.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> SeqslamDescriptorOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> SeqslamDescriptorOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> SeqslamDescriptorOptions:
        ...
    def __eq__(self, arg0: SeqslamDescriptorOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def gray_weights(self) -> typing.Any:
        """
        colour to gray: Matlab rgb2gray or OpenCV weights (matlab, opencv)
        """
    @gray_weights.setter
    def gray_weights(self, arg1: typing.Any) -> None:
        ...
    @property
    def height(self) -> typing.Any:
        """
        down-sampled height (OpenSeqSLAM: 32)
        """
    @height.setter
    def height(self, arg1: typing.Any) -> None:
        ...
    @property
    def patch_size(self) -> typing.Any:
        """
        patch normalisation side (OpenSeqSLAM: 8)
        """
    @patch_size.setter
    def patch_size(self, arg1: typing.Any) -> None:
        ...
    @property
    def resize(self) -> typing.Any:
        """
        down-sampling interpolation (area, lanczos)
        """
    @resize.setter
    def resize(self, arg1: typing.Any) -> None:
        ...
    @property
    def round_gray(self) -> typing.Any:
        """
        round the gray image to 8 bits (Matlab uint8)
        """
    @round_gray.setter
    def round_gray(self, arg1: typing.Any) -> None:
        ...
    @property
    def round_output(self) -> typing.Any:
        """
        round the normalised patches to 8 bits (OpenSeqSLAM)
        """
    @round_output.setter
    def round_output(self, arg1: typing.Any) -> None:
        ...
    @property
    def width(self) -> typing.Any:
        """
        down-sampled width (OpenSeqSLAM: 64)
        """
    @width.setter
    def width(self, arg1: typing.Any) -> None:
        ...
class HandFeatureOptions:
    """
    MediaPipe Hands pose features, method 'hands' (--features.hands.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> HandFeatureOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> HandFeatureOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> HandFeatureOptions:
        ...
    def __eq__(self, arg0: HandFeatureOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def association_iou(self) -> typing.Any:
        """
        IoU above which a palm crop is a tracked hand's (MediaPipe: 0.5)
        """
    @association_iou.setter
    def association_iou(self, arg1: typing.Any) -> None:
        ...
    @property
    def frame_stride(self) -> typing.Any:
        """
        hand tracker on every k-th frame, the last descriptor held in between (1 = every frame)
        """
    @frame_stride.setter
    def frame_stride(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_model(self) -> typing.Any:
        """
        hand landmark ONNX model (MediaPipe's lite: 0.6x the full's time)
        """
    @landmark_model.setter
    def landmark_model(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_scale(self) -> typing.Any:
        """
        landmarks -> next frame's crop scale (MediaPipe: 2.0)
        """
    @landmark_scale.setter
    def landmark_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_shift_y(self) -> typing.Any:
        """
        landmarks -> next frame's crop shift, in box heights (MediaPipe: -0.1)
        """
    @landmark_shift_y.setter
    def landmark_shift_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_num_hands(self) -> typing.Any:
        """
        hands tracked at most (MediaPipe: 2)
        """
    @max_num_hands.setter
    def max_num_hands(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_detection_confidence(self) -> typing.Any:
        """
        palm detection score threshold (MediaPipe: 0.5)
        """
    @min_detection_confidence.setter
    def min_detection_confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_tracking_confidence(self) -> typing.Any:
        """
        landmark presence below this drops the track (MediaPipe: 0.5)
        """
    @min_tracking_confidence.setter
    def min_tracking_confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def nms_threshold(self) -> typing.Any:
        """
        IoU of the palm detector's weighted NMS (MediaPipe: 0.3)
        """
    @nms_threshold.setter
    def nms_threshold(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_model(self) -> typing.Any:
        """
        palm detector ONNX model (a path or a name in the model folder)
        """
    @palm_model.setter
    def palm_model(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_scale(self) -> typing.Any:
        """
        palm box -> hand crop scale (MediaPipe: 2.6)
        """
    @palm_scale.setter
    def palm_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_shift_y(self) -> typing.Any:
        """
        palm box -> hand crop shift along the hand, in box heights (MediaPipe: -0.5)
        """
    @palm_shift_y.setter
    def palm_shift_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_tile_overlap(self) -> typing.Any:
        """
        overlap of neighbouring tiles (fraction of a tile)
        """
    @palm_tile_overlap.setter
    def palm_tile_overlap(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_tiles(self) -> typing.Any:
        """
        palm detection also on a tiles x tiles grid (1 = MediaPipe's whole frame only)
        """
    @palm_tiles.setter
    def palm_tiles(self, arg1: typing.Any) -> None:
        ...
    @property
    def static_image_mode(self) -> typing.Any:
        """
        palm detection on every frame (MediaPipe's static_image_mode)
        """
    @static_image_mode.setter
    def static_image_mode(self, arg1: typing.Any) -> None:
        ...
    @property
    def threads(self) -> typing.Any:
        """
        OpenCV threads before each forward (0 = unchanged)
        """
    @threads.setter
    def threads(self, arg1: typing.Any) -> None:
        ...
    @property
    def velocity_window(self) -> typing.Any:
        """
        frames between the two samples of a velocity
        """
    @velocity_window.setter
    def velocity_window(self, arg1: typing.Any) -> None:
        ...
class StackOptions:
    """
    The stack method's blocks and weights (--features.stack.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> StackOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> StackOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> StackOptions:
        ...
    def __eq__(self, arg0: StackOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def methods(self) -> typing.Any:
        """
        the blocks' methods, in order (registered, no repeats, not stack)
        """
    @methods.setter
    def methods(self, arg1: typing.Any) -> None:
        ...
    @property
    def weights(self) -> typing.Any:
        """
        block weights, one per method (empty = all 1)
        """
    @weights.setter
    def weights(self, arg1: typing.Any) -> None:
        ...
class HandCropOptions:
    """
    CNN features of the hands' crop, method 'cnn_hands' (keys of its options JSON; the CNN's under 'cnn').
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> HandCropOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> HandCropOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> HandCropOptions:
        ...
    def __eq__(self, arg0: HandCropOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def association_iou(self) -> typing.Any:
        """
        IoU above which a palm crop is a tracked hand's (MediaPipe: 0.5)
        """
    @association_iou.setter
    def association_iou(self, arg1: typing.Any) -> None:
        ...
    @property
    def box_scale(self) -> typing.Any:
        """
        scale of each hand's crop about its centre before the union (1 = MediaPipe's crop)
        """
    @box_scale.setter
    def box_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def cnn(self) -> CnnFeatureOptions:
        """
        the cnn options
        """
    @cnn.setter
    def cnn(self, arg1: CnnFeatureOptions) -> None:
        ...
    @property
    def descriptor_flags(self) -> typing.Any:
        """
        the descriptor starts with the 3 flags (left, right, crop source / 3); false: the crop's CNN feature alone
        """
    @descriptor_flags.setter
    def descriptor_flags(self, arg1: typing.Any) -> None:
        ...
    @property
    def hold_frames(self) -> typing.Any:
        """
        frames a lost hands' crop is held before the motion region (0 = never)
        """
    @hold_frames.setter
    def hold_frames(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_model(self) -> typing.Any:
        """
        hand landmark ONNX model (MediaPipe's lite: 0.6x the full's time)
        """
    @landmark_model.setter
    def landmark_model(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_scale(self) -> typing.Any:
        """
        landmarks -> next frame's crop scale (MediaPipe: 2.0)
        """
    @landmark_scale.setter
    def landmark_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_shift_y(self) -> typing.Any:
        """
        landmarks -> next frame's crop shift, in box heights (MediaPipe: -0.1)
        """
    @landmark_shift_y.setter
    def landmark_shift_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_num_hands(self) -> typing.Any:
        """
        hands tracked at most (MediaPipe: 2)
        """
    @max_num_hands.setter
    def max_num_hands(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_detection_confidence(self) -> typing.Any:
        """
        palm detection score threshold (MediaPipe: 0.5)
        """
    @min_detection_confidence.setter
    def min_detection_confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_motion_fraction(self) -> typing.Any:
        """
        fraction of moving pixels the motion region needs (else the whole frame)
        """
    @min_motion_fraction.setter
    def min_motion_fraction(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_side(self) -> typing.Any:
        """
        the square crop's side: at least this fraction of the frame's shorter side
        """
    @min_side.setter
    def min_side(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_tracking_confidence(self) -> typing.Any:
        """
        landmark presence below this drops the track (MediaPipe: 0.5)
        """
    @min_tracking_confidence.setter
    def min_tracking_confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def motion_fallback(self) -> typing.Any:
        """
        the region that moved where no hand is found (false: the whole frame)
        """
    @motion_fallback.setter
    def motion_fallback(self, arg1: typing.Any) -> None:
        ...
    @property
    def motion_quantile(self) -> typing.Any:
        """
        the motion region: quantiles (q, 1 - q) of the moving pixels' x and y
        """
    @motion_quantile.setter
    def motion_quantile(self, arg1: typing.Any) -> None:
        ...
    @property
    def motion_threshold(self) -> typing.Any:
        """
        gray difference (0-255) of a moving pixel
        """
    @motion_threshold.setter
    def motion_threshold(self, arg1: typing.Any) -> None:
        ...
    @property
    def motion_width(self) -> typing.Any:
        """
        width of the gray image the motion is measured on
        """
    @motion_width.setter
    def motion_width(self, arg1: typing.Any) -> None:
        ...
    @property
    def nms_threshold(self) -> typing.Any:
        """
        IoU of the palm detector's weighted NMS (MediaPipe: 0.3)
        """
    @nms_threshold.setter
    def nms_threshold(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_model(self) -> typing.Any:
        """
        palm detector ONNX model (a path or a name in the model folder)
        """
    @palm_model.setter
    def palm_model(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_scale(self) -> typing.Any:
        """
        palm box -> hand crop scale (MediaPipe: 2.6)
        """
    @palm_scale.setter
    def palm_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_shift_y(self) -> typing.Any:
        """
        palm box -> hand crop shift along the hand, in box heights (MediaPipe: -0.5)
        """
    @palm_shift_y.setter
    def palm_shift_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_tile_overlap(self) -> typing.Any:
        """
        overlap of neighbouring tiles (fraction of a tile)
        """
    @palm_tile_overlap.setter
    def palm_tile_overlap(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_tiles(self) -> typing.Any:
        """
        palm detection also on a tiles x tiles grid (1 = MediaPipe's whole frame only)
        """
    @palm_tiles.setter
    def palm_tiles(self, arg1: typing.Any) -> None:
        ...
    @property
    def static_image_mode(self) -> typing.Any:
        """
        palm detection on every frame (MediaPipe's static_image_mode)
        """
    @static_image_mode.setter
    def static_image_mode(self, arg1: typing.Any) -> None:
        ...
    @property
    def threads(self) -> typing.Any:
        """
        OpenCV threads before each forward (0 = unchanged)
        """
    @threads.setter
    def threads(self, arg1: typing.Any) -> None:
        ...
class HandMotionOptions:
    """
    HOF/MBH in the hand regions, method 'hofmbh_hands' (keys of its options JSON).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> HandMotionOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> HandMotionOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> HandMotionOptions:
        ...
    def __eq__(self, arg0: HandMotionOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def association_iou(self) -> typing.Any:
        """
        IoU above which a palm crop is a tracked hand's (MediaPipe: 0.5)
        """
    @association_iou.setter
    def association_iou(self, arg1: typing.Any) -> None:
        ...
    @property
    def bins(self) -> typing.Any:
        """
        orientation bins over 360 degrees (IDT: 8)
        """
    @bins.setter
    def bins(self, arg1: typing.Any) -> None:
        ...
    @property
    def box_scale(self) -> typing.Any:
        """
        scale of the hand crop about its centre before its box is taken (1 = MediaPipe's crop)
        """
    @box_scale.setter
    def box_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def dis_preset(self) -> typing.Any:
        """
        DIS preset (ultrafast, fast, medium)
        """
    @dis_preset.setter
    def dis_preset(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow(self) -> typing.Any:
        """
        dense flow: farneback (paper) or dis (farneback, dis)
        """
    @flow.setter
    def flow(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow_height(self) -> typing.Any:
        """
        flow working height; 0 = aspect ratio
        """
    @flow_height.setter
    def flow_height(self, arg1: typing.Any) -> None:
        ...
    @property
    def flow_width(self) -> typing.Any:
        """
        flow working width; 0 = native (paper)
        """
    @flow_width.setter
    def flow_width(self, arg1: typing.Any) -> None:
        ...
    @property
    def frames_per_cell(self) -> typing.Any:
        """
        frame pairs per temporal cell (IDT: 15 / 3 = 5)
        """
    @frames_per_cell.setter
    def frames_per_cell(self, arg1: typing.Any) -> None:
        ...
    @property
    def gaussian_window(self) -> typing.Any:
        """
        Farneback Gaussian window
        """
    @gaussian_window.setter
    def gaussian_window(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_cols(self) -> typing.Any:
        """
        spatial cells across (IDT: 2)
        """
    @grid_cols.setter
    def grid_cols(self, arg1: typing.Any) -> None:
        ...
    @property
    def grid_rows(self) -> typing.Any:
        """
        spatial cells down (IDT: 2)
        """
    @grid_rows.setter
    def grid_rows(self, arg1: typing.Any) -> None:
        ...
    @property
    def hof(self) -> typing.Any:
        """
        histogram of flow
        """
    @hof.setter
    def hof(self, arg1: typing.Any) -> None:
        ...
    @property
    def iterations(self) -> typing.Any:
        """
        Farneback iterations per level
        """
    @iterations.setter
    def iterations(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_model(self) -> typing.Any:
        """
        hand landmark ONNX model (MediaPipe's lite: 0.6x the full's time)
        """
    @landmark_model.setter
    def landmark_model(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_scale(self) -> typing.Any:
        """
        landmarks -> next frame's crop scale (MediaPipe: 2.0)
        """
    @landmark_scale.setter
    def landmark_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def landmark_shift_y(self) -> typing.Any:
        """
        landmarks -> next frame's crop shift, in box heights (MediaPipe: -0.1)
        """
    @landmark_shift_y.setter
    def landmark_shift_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def levels(self) -> typing.Any:
        """
        Farneback pyramid levels
        """
    @levels.setter
    def levels(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_num_hands(self) -> typing.Any:
        """
        hands tracked at most (MediaPipe: 2)
        """
    @max_num_hands.setter
    def max_num_hands(self, arg1: typing.Any) -> None:
        ...
    @property
    def mbhx(self) -> typing.Any:
        """
        motion boundary histogram of the flow's x component
        """
    @mbhx.setter
    def mbhx(self, arg1: typing.Any) -> None:
        ...
    @property
    def mbhy(self) -> typing.Any:
        """
        motion boundary histogram of the flow's y component
        """
    @mbhy.setter
    def mbhy(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_detection_confidence(self) -> typing.Any:
        """
        palm detection score threshold (MediaPipe: 0.5)
        """
    @min_detection_confidence.setter
    def min_detection_confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_flow(self) -> typing.Any:
        """
        zero-motion bin threshold in flow pixels (IDT: 0.4)
        """
    @min_flow.setter
    def min_flow(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_tracking_confidence(self) -> typing.Any:
        """
        landmark presence below this drops the track (MediaPipe: 0.5)
        """
    @min_tracking_confidence.setter
    def min_tracking_confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def nms_threshold(self) -> typing.Any:
        """
        IoU of the palm detector's weighted NMS (MediaPipe: 0.3)
        """
    @nms_threshold.setter
    def nms_threshold(self, arg1: typing.Any) -> None:
        ...
    @property
    def normalization(self) -> typing.Any:
        """
        root_l1 (RootSIFT, IDT), l2 or none (root_l1, l2, none)
        """
    @normalization.setter
    def normalization(self, arg1: typing.Any) -> None:
        ...
    @property
    def num_regions(self) -> typing.Any:
        """
        region slots when regions are pushed (1 = the whole frame)
        """
    @num_regions.setter
    def num_regions(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_model(self) -> typing.Any:
        """
        palm detector ONNX model (a path or a name in the model folder)
        """
    @palm_model.setter
    def palm_model(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_scale(self) -> typing.Any:
        """
        palm box -> hand crop scale (MediaPipe: 2.6)
        """
    @palm_scale.setter
    def palm_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_shift_y(self) -> typing.Any:
        """
        palm box -> hand crop shift along the hand, in box heights (MediaPipe: -0.5)
        """
    @palm_shift_y.setter
    def palm_shift_y(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_tile_overlap(self) -> typing.Any:
        """
        overlap of neighbouring tiles (fraction of a tile)
        """
    @palm_tile_overlap.setter
    def palm_tile_overlap(self, arg1: typing.Any) -> None:
        ...
    @property
    def palm_tiles(self) -> typing.Any:
        """
        palm detection also on a tiles x tiles grid (1 = MediaPipe's whole frame only)
        """
    @palm_tiles.setter
    def palm_tiles(self, arg1: typing.Any) -> None:
        ...
    @property
    def poly_n(self) -> typing.Any:
        """
        Farneback polynomial neighbourhood (5 or 7)
        """
    @poly_n.setter
    def poly_n(self, arg1: typing.Any) -> None:
        ...
    @property
    def poly_sigma(self) -> typing.Any:
        """
        Farneback polynomial sigma
        """
    @poly_sigma.setter
    def poly_sigma(self, arg1: typing.Any) -> None:
        ...
    @property
    def pyr_scale(self) -> typing.Any:
        """
        Farneback pyramid scale
        """
    @pyr_scale.setter
    def pyr_scale(self, arg1: typing.Any) -> None:
        ...
    @property
    def static_image_mode(self) -> typing.Any:
        """
        palm detection on every frame (MediaPipe's static_image_mode)
        """
    @static_image_mode.setter
    def static_image_mode(self, arg1: typing.Any) -> None:
        ...
    @property
    def temporal_cells(self) -> typing.Any:
        """
        trailing temporal cells (IDT: 3)
        """
    @temporal_cells.setter
    def temporal_cells(self, arg1: typing.Any) -> None:
        ...
    @property
    def threads(self) -> typing.Any:
        """
        OpenCV threads before each forward (0 = unchanged)
        """
    @threads.setter
    def threads(self, arg1: typing.Any) -> None:
        ...
    @property
    def whole_frame(self) -> typing.Any:
        """
        prepend the whole-frame grid descriptor (shares the flow)
        """
    @whole_frame.setter
    def whole_frame(self, arg1: typing.Any) -> None:
        ...
    @property
    def winsize(self) -> typing.Any:
        """
        Farneback window size
        """
    @winsize.setter
    def winsize(self, arg1: typing.Any) -> None:
        ...
class ExtractorOptions:
    """
    A frame-feature method and its options.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> ExtractorOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> ExtractorOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> ExtractorOptions:
        ...
    def __eq__(self, arg0: ExtractorOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def fhdof(self) -> FhdofOptions:
        """
        the fhdof options
        """
    @fhdof.setter
    def fhdof(self, arg1: FhdofOptions) -> None:
        ...
    @property
    def method(self) -> typing.Any:
        """
        registered feature method (fhdof, seqslam, cnn, hofmbh, stack, hands, ...)
        """
    @method.setter
    def method(self, arg1: typing.Any) -> None:
        ...
    @property
    def method_options_json(self) -> typing.Any:
        """
        options of any other method as a flat JSON object ({} = its defaults)
        """
    @method_options_json.setter
    def method_options_json(self, arg1: typing.Any) -> None:
        ...
class OnlineRecognizerOptions:
    """
    The on-line recognizer (--online.*; the tracker: --track.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> OnlineRecognizerOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> OnlineRecognizerOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> OnlineRecognizerOptions:
        ...
    def __eq__(self, arg0: OnlineRecognizerOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def cnn(self) -> CnnFeatureOptions:
        """
        the cnn options
        """
    @cnn.setter
    def cnn(self, arg1: CnnFeatureOptions) -> None:
        ...
    @property
    def consistency(self) -> TemporalConsistencyOptions:
        """
        the consistency options
        """
    @consistency.setter
    def consistency(self, arg1: TemporalConsistencyOptions) -> None:
        ...
    @property
    def difference(self) -> DifferenceMatrixOptions:
        """
        the difference options
        """
    @difference.setter
    def difference(self, arg1: DifferenceMatrixOptions) -> None:
        ...
    @property
    def enhancement(self) -> ContrastEnhancementOptions:
        """
        the enhancement options
        """
    @enhancement.setter
    def enhancement(self, arg1: ContrastEnhancementOptions) -> None:
        ...
    @property
    def extractor(self) -> ExtractorOptions:
        """
        the extractor options
        """
    @extractor.setter
    def extractor(self, arg1: ExtractorOptions) -> None:
        ...
    @property
    def fps(self) -> typing.Any:
        """
        observation frame rate (0: seconds are NaN)
        """
    @fps.setter
    def fps(self, arg1: typing.Any) -> None:
        ...
    @property
    def hysteresis_frames(self) -> typing.Any:
        """
        consecutive frames a new segment must be seen to become current
        """
    @hysteresis_frames.setter
    def hysteresis_frames(self, arg1: typing.Any) -> None:
        ...
    @property
    def max_speed(self) -> typing.Any:
        """
        speed clamp (reference frames per observation frame)
        """
    @max_speed.setter
    def max_speed(self, arg1: typing.Any) -> None:
        ...
    @property
    def method(self) -> typing.Any:
        """
        matcher (fhdof, seqslam, tpdf, track)
        """
    @method.setter
    def method(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_confidence(self) -> typing.Any:
        """
        frames below this confidence neither change nor announce
        """
    @min_confidence.setter
    def min_confidence(self, arg1: typing.Any) -> None:
        ...
    @property
    def min_speed(self) -> typing.Any:
        """
        speed clamp (reference frames per observation frame)
        """
    @min_speed.setter
    def min_speed(self, arg1: typing.Any) -> None:
        ...
    @property
    def next_action_rule(self) -> typing.Any:
        """
        next-action rule (first_pending, reference_successor)
        """
    @next_action_rule.setter
    def next_action_rule(self, arg1: typing.Any) -> None:
        ...
    @property
    def num_threads(self) -> typing.Any:
        """
        threads of the per-frame reference products (0 = OpenMP's)
        """
    @num_threads.setter
    def num_threads(self, arg1: typing.Any) -> None:
        ...
    @property
    def pooling(self) -> RankPoolingOptions:
        """
        the pooling options
        """
    @pooling.setter
    def pooling(self, arg1: RankPoolingOptions) -> None:
        ...
    @property
    def reference_precision(self) -> typing.Any:
        """
        storage of the reference for the per-frame products (float32, float16)
        """
    @reference_precision.setter
    def reference_precision(self, arg1: typing.Any) -> None:
        ...
    @property
    def search(self) -> SeqslamSearchOptions:
        """
        the search options
        """
    @search.setter
    def search(self, arg1: SeqslamSearchOptions) -> None:
        ...
    @property
    def seqslam(self) -> SeqslamBaselineOptions:
        """
        the seqslam options
        """
    @seqslam.setter
    def seqslam(self, arg1: SeqslamBaselineOptions) -> None:
        ...
    @property
    def similarity(self) -> CosineSimilarityOptions:
        """
        the similarity options
        """
    @similarity.setter
    def similarity(self, arg1: CosineSimilarityOptions) -> None:
        ...
    @property
    def speed_window(self) -> typing.Any:
        """
        frames over which the observed speed is estimated
        """
    @speed_window.setter
    def speed_window(self, arg1: typing.Any) -> None:
        ...
    @property
    def track_features(self) -> ExtractorOptions:
        """
        the track_features options
        """
    @track_features.setter
    def track_features(self, arg1: ExtractorOptions) -> None:
        ...
    @property
    def tracker(self) -> StepTrackerOptions:
        """
        the tracker options
        """
    @tracker.setter
    def tracker(self, arg1: StepTrackerOptions) -> None:
        ...
    @property
    def visit_fraction(self) -> typing.Any:
        """
        a segment is visited once current on this fraction of its reference length
        """
    @visit_fraction.setter
    def visit_fraction(self, arg1: typing.Any) -> None:
        ...
class CausalTemporalConsistency:
    """
    On-line TPDF temporal-consistency search: add one observation column (m similarities, non-candidates -inf) at a time; each frame is decided from the columns seen so far.
    """
    def __init__(self, num_reference: int, max_obs_step: int = 2, min_ref_step: int = 1, max_ref_step: int = 2, min_chain_length: int = 10, node_reward: float = 1.0, min_similarity: float = ...) -> None:
        ...
    def add_column(self, column: numpy.ndarray) -> tuple:
        """
        Adds the next column; returns (obs_frame, ref_frame or -1, score).
        """
    @property
    def num_columns(self) -> int:
        ...
class CoverageCounts:
    """
    TP/FP/FN and ratios at one threshold.
    """
    def __repr__(self) -> str:
        ...
    def as_dict(self) -> dict:
        ...
    @property
    def f1(self) -> float:
        """
        2PR / (P + R), 0 if undefined.
        """
    @property
    def fn(self) -> int:
        """
        Within-class areas not hit.
        """
    @property
    def fp(self) -> int:
        """
        Between-class areas hit.
        """
    @property
    def precision(self) -> float:
        """
        TP / (TP + FP), 0 if undefined.
        """
    @property
    def recall(self) -> float:
        """
        TP / (TP + FN), 0 if undefined.
        """
    @property
    def threshold(self) -> float:
        """
        Hit: coverage > threshold.
        """
    @property
    def tp(self) -> int:
        """
        Within-class areas hit.
        """
class CoverageArea:
    """
    One ground-truth area and its coverage.
    """
    def __repr__(self) -> str:
        ...
    def as_dict(self) -> dict:
        ...
    @property
    def coverage(self) -> float:
        """
        matched_points / min(ref_length, obs_length).
        """
    @property
    def matched_points(self) -> int:
        """
        Distinct points inside.
        """
    @property
    def obs_action(self) -> str:
        """
        Observation action name.
        """
    @property
    def obs_class(self) -> int:
        """
        Observation class id.
        """
    @property
    def obs_length(self) -> int:
        """
        Observation frames of the area.
        """
    @property
    def rects(self) -> list:
        """
        Rectangles (ref_start, ref_end, obs_start, obs_end), inclusive.
        """
    @property
    def ref_action(self) -> str:
        """
        Reference action name.
        """
    @property
    def ref_class(self) -> int:
        """
        Reference class id.
        """
    @property
    def ref_length(self) -> int:
        """
        Reference frames of the area.
        """
    @property
    def within_class(self) -> bool:
        """
        TP candidate (else FP).
        """
class ClassCoverageResult:
    """
    Result of evaluate_class_coverage.
    """
    def __repr__(self) -> str:
        ...
    def as_dict(self) -> dict:
        ...
    def counts_at(self, threshold: float) -> CoverageCounts:
        """
        CoverageCounts at any threshold.
        """
    def report(self) -> str:
        """
        Human-readable report.
        """
    @property
    def areas(self) -> list[CoverageArea]:
        """
        All areas, within-class first.
        """
    @property
    def at_fixed(self) -> CoverageCounts:
        """
        At the fixed threshold.
        """
    @property
    def best(self) -> CoverageCounts:
        """
        Sweep entry with the highest F1.
        """
    @property
    def class_names(self) -> list[str]:
        ...
    @property
    def classes_only_in_observation(self) -> list[int]:
        ...
    @property
    def classes_only_in_reference(self) -> list[int]:
        ...
    @property
    def f1(self) -> numpy.ndarray[numpy.float64]:
        """
        F1 at each sweep threshold (numpy array).
        """
    @property
    def num_between_areas(self) -> int:
        ...
    @property
    def num_duplicates(self) -> int:
        ...
    @property
    def num_in_between_areas(self) -> int:
        ...
    @property
    def num_in_within_areas(self) -> int:
        ...
    @property
    def num_matches(self) -> int:
        ...
    @property
    def num_no_match(self) -> int:
        ...
    @property
    def num_unlabelled(self) -> int:
        ...
    @property
    def num_within_areas(self) -> int:
        ...
    @property
    def precision(self) -> numpy.ndarray[numpy.float64]:
        """
        Precision at each sweep threshold (numpy array).
        """
    @property
    def recall(self) -> numpy.ndarray[numpy.float64]:
        """
        Recall at each sweep threshold (numpy array).
        """
    @property
    def sweep(self) -> list[CoverageCounts]:
        """
        CoverageCounts per sweep threshold.
        """
    @property
    def thresholds(self) -> numpy.ndarray[numpy.float64]:
        """
        Sweep thresholds (numpy array).
        """
class CoverageSummary:
    """
    Micro-average of several class-coverage results.
    """
    def __repr__(self) -> str:
        ...
    def report(self) -> str:
        ...
    @property
    def at_fixed(self) -> CoverageCounts:
        ...
    @property
    def best(self) -> CoverageCounts:
        ...
    @property
    def f1(self) -> numpy.ndarray[numpy.float64]:
        """
        F1 at each sweep threshold (numpy array).
        """
    @property
    def pairs(self) -> int:
        ...
    @property
    def precision(self) -> numpy.ndarray[numpy.float64]:
        """
        Precision at each sweep threshold (numpy array).
        """
    @property
    def recall(self) -> numpy.ndarray[numpy.float64]:
        """
        Recall at each sweep threshold (numpy array).
        """
    @property
    def sweep(self) -> list[CoverageCounts]:
        ...
    @property
    def thresholds(self) -> numpy.ndarray[numpy.float64]:
        """
        Sweep thresholds (numpy array).
        """
class FrameEvaluationResult:
    """
    Result of evaluate_frames.
    """
    def __repr__(self) -> str:
        ...
    def as_dict(self) -> dict:
        ...
    def report(self) -> str:
        ...
    @property
    def f1(self) -> float:
        ...
    @property
    def frame_tolerance(self) -> int:
        ...
    @property
    def has_alignment(self) -> bool:
        ...
    @property
    def max_abs_frame_error(self) -> int:
        ...
    @property
    def mean_abs_frame_error(self) -> float:
        ...
    @property
    def median_abs_frame_error(self) -> float:
        ...
    @property
    def num_aligned(self) -> int:
        ...
    @property
    def num_correct(self) -> int:
        ...
    @property
    def num_duplicates(self) -> int:
        ...
    @property
    def num_evaluated(self) -> int:
        ...
    @property
    def num_labelled_obs_frames(self) -> int:
        ...
    @property
    def num_matches(self) -> int:
        ...
    @property
    def num_no_match(self) -> int:
        ...
    @property
    def num_recall_frames(self) -> int:
        ...
    @property
    def num_recalled_frames(self) -> int:
        ...
    @property
    def num_unlabelled(self) -> int:
        ...
    @property
    def precision(self) -> float:
        ...
    @property
    def recall(self) -> float:
        ...
    @property
    def within_tolerance(self) -> float:
        ...
class ClassStepScore:
    """
    Per-class frame scores of one pair.
    """
    def __repr__(self) -> str:
        ...
    @property
    def accuracy(self) -> float:
        """
        correct / support (NaN without support).
        """
    @property
    def action(self) -> str:
        ...
    @property
    def cls(self) -> int:
        ...
    @property
    def correct(self) -> int:
        ...
    @property
    def coverage(self) -> float:
        """
        Class coverage of the within-class area (NaN if none).
        """
    @property
    def coverage_hit(self) -> bool:
        """
        coverage > the fixed threshold.
        """
    @property
    def f1(self) -> float:
        ...
    @property
    def has_coverage(self) -> bool:
        ...
    @property
    def in_observation(self) -> bool:
        ...
    @property
    def in_reference(self) -> bool:
        ...
    @property
    def precision(self) -> float:
        ...
    @property
    def predicted(self) -> int:
        """
        Labelled observation frames predicted the class.
        """
    @property
    def recall(self) -> float:
        ...
    @property
    def support(self) -> int:
        """
        Labelled observation frames of the class.
        """
class StepAccuracyResult:
    """
    Result of evaluate_step_accuracy.
    """
    def __repr__(self) -> str:
        ...
    def report(self) -> str:
        ...
    @property
    def accuracy(self) -> float:
        ...
    @property
    def classes(self) -> list[ClassStepScore]:
        """
        ClassStepScore per class id.
        """
    @property
    def correct_frames(self) -> int:
        ...
    @property
    def labelled_frames(self) -> int:
        ...
    @property
    def matched_frames(self) -> int:
        ...
    @property
    def unmatched_frames(self) -> int:
        ...
class CalibrationResult:
    """
    Result of evaluate_calibration.
    """
    def __repr__(self) -> str:
        ...
    def report(self) -> str:
        ...
    @property
    def bins(self) -> list:
        """
        The reliability table: one dict per bin.
        """
    @property
    def expected_calibration_error(self) -> float:
        ...
    @property
    def frames(self) -> int:
        ...
    @property
    def high_accuracy(self) -> float:
        """
        Fraction right among frames with confidence >= high_confidence (NaN if none).
        """
    @property
    def high_confidence(self) -> float:
        ...
    @property
    def high_frames(self) -> int:
        ...
    @property
    def high_right(self) -> int:
        ...
    @property
    def high_share(self) -> float:
        ...
    @property
    def right(self) -> int:
        ...
class OnlineRecognizer:
    """
    On-line recognition of the current and next action against a one-shot
    reference (causal; constant work and memory per frame).
    
    OnlineRecognizer(reference_features, ref_labels, actions=[], method="fhdof",
                     **options)
    
    reference_features: (n, d) array of the reference run's frame descriptors,
      or a path (video, image folder, clip list, or .h5 feature file).
    ref_labels: a label CSV path or a list of (action, start, end).
    actions: the task's action list (empty: from the labels).
    method: "fhdof", "seqslam", "tpdf" or "track" (the step tracker, recommended;
      its options as options_json='{"track": {"emission": {"beta": 0.5}}}';
      '{"track": {"fixed_lag": 10}}' adds the step of the frame 10 frames back,
      smoothed over the frames since, to every estimate: lagged_frame,
      lagged_action, lagged_action_id, lagged_probability, lagged_confidence).
    options: hysteresis_frames, min_confidence, next_action_rule
      ("first_pending" | "reference_successor"), speed_window, fps, num_threads,
      reference_precision ("float32" | "float16"), ds, vmin, vmax, vstep, rwindow,
      max_ratio, enhancement_window, window (TPDF W), k, min_chain_length,
      max_obs_step, max_ref_step, solver ("ceres" | "approximate").
    """
    def __init__(self, reference_features: typing.Any, ref_labels: typing.Any, actions: list[str] = [], method: str = 'fhdof', **kwargs) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def latest(self) -> dict:
        """
        The last estimate (thread-safe; frame = -1 before the first).
        """
    def push(self, frame_or_descriptor: numpy.ndarray, stamp: float | None = None) -> dict:
        """
        Feed the next frame (uint8 image) or descriptor (1-D), with its capture time in seconds (stamp; None: frames / fps); returns the estimate as a dict (frame, stamp, ref_frame, score, confidence, announced, action, next_action, progress, speed, frames_to_next, seconds_to_next, action_probabilities, latency_ms, fixed_lag, lagged_frame, lagged_action, lagged_action_id, lagged_probability, lagged_confidence (track.fixed_lag L > 0: the step of frame - L, smoothed; -1 / '' before L frames and for the paper's methods), ...). Releases the GIL.
        """
    def reset(self) -> None:
        """
        Start a new observation run (keeps the reference).
        """
    @property
    def actions(self) -> list[str]:
        ...
    @property
    def buffer_floats(self) -> int:
        ...
    @property
    def dim(self) -> int:
        ...
    @property
    def frames(self) -> int:
        ...
    @property
    def reference_frames(self) -> int:
        ...
class OverlayRenderer:
    """
    The live overlay (include/artis/online/overlay.h), the same picture as
    artis_online --overlay and the ROS node's ~overlay: the camera frame beside the
    matched reference frame, current / next action, progress, time to next and a
    strip of the recent matches. Built from an OnlineRecognizer (its actions,
    reference labels and length); keeps the last `history` estimates.
    """
    def __init__(self, recognizer: OnlineRecognizer, panel_height: int = 240, history: int = 150, strip_height: int = 90) -> None:
        ...
    def render(self, frame: numpy.ndarray, reference_frame: numpy.ndarray | None, estimate: dict) -> numpy.ndarray:
        """
        Add `estimate` (a push() dict) to the history and draw the overlay (uint8 BGR, H x W x 3). reference_frame may be None.
        """
    def reset(self) -> None:
        ...
class ClassCoverageOptions:
    """
    Class-coverage evaluation (--eval.coverage.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> ClassCoverageOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> ClassCoverageOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> ClassCoverageOptions:
        ...
    def __eq__(self, arg0: ClassCoverageOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def area_mode(self) -> typing.Any:
        """
        areas of repeated classes: class-union (paper) or segment-pairs (class-union, segment-pairs)
        """
    @area_mode.setter
    def area_mode(self, arg1: typing.Any) -> None:
        ...
    @property
    def fixed_threshold(self) -> typing.Any:
        """
        threshold of the reported operating point (hit: coverage > it)
        """
    @fixed_threshold.setter
    def fixed_threshold(self, arg1: typing.Any) -> None:
        ...
    @property
    def sweep_thresholds(self) -> typing.Any:
        """
        thresholds of the P/R sweep, increasing (0, 0.05, ..., 1)
        """
    @sweep_thresholds.setter
    def sweep_thresholds(self, arg1: typing.Any) -> None:
        ...
class FrameEvaluationOptions:
    """
    Frame-based evaluation (--eval.frames.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> FrameEvaluationOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> FrameEvaluationOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> FrameEvaluationOptions:
        ...
    def __eq__(self, arg0: FrameEvaluationOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def count_unmatchable_frames(self) -> typing.Any:
        """
        frame recall also counts frames of actions the reference lacks
        """
    @count_unmatchable_frames.setter
    def count_unmatchable_frames(self, arg1: typing.Any) -> None:
        ...
    @property
    def frame_tolerance(self) -> typing.Any:
        """
        frames within which an aligned match counts as close
        """
    @frame_tolerance.setter
    def frame_tolerance(self, arg1: typing.Any) -> None:
        ...
class RandomBaselineOptions:
    """
    The random-alignment baseline (--eval.random_baseline.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> RandomBaselineOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> RandomBaselineOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> RandomBaselineOptions:
        ...
    def __eq__(self, arg0: RandomBaselineOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def first_seed(self) -> typing.Any:
        """
        the seeds are first_seed, first_seed + 1, ...
        """
    @first_seed.setter
    def first_seed(self, arg1: typing.Any) -> None:
        ...
    @property
    def seeds(self) -> typing.Any:
        """
        seeds the random-alignment baseline is averaged over
        """
    @seeds.setter
    def seeds(self, arg1: typing.Any) -> None:
        ...
class CalibrationOptions:
    """
    Calibration of the on-line confidence (--eval.calibration.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> CalibrationOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> CalibrationOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> CalibrationOptions:
        ...
    def __eq__(self, arg0: CalibrationOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def bins(self) -> typing.Any:
        """
        bins of the reliability table
        """
    @bins.setter
    def bins(self, arg1: typing.Any) -> None:
        ...
    @property
    def high_confidence(self) -> typing.Any:
        """
        on-line calibration: share and accuracy of the frames reported with at least this confidence
        """
    @high_confidence.setter
    def high_confidence(self, arg1: typing.Any) -> None:
        ...
class PipelineOptions:
    """
    The decode pipeline (--pipeline.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> PipelineOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> PipelineOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> PipelineOptions:
        ...
    def __eq__(self, arg0: PipelineOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def queue_size(self) -> typing.Any:
        """
        frames decoded ahead of the feature computation
        """
    @queue_size.setter
    def queue_size(self, arg1: typing.Any) -> None:
        ...
    @property
    def threaded(self) -> typing.Any:
        """
        decode (and prepare) frames on a second thread
        """
    @threaded.setter
    def threaded(self, arg1: typing.Any) -> None:
        ...
class EvaluationFeatureOptions:
    """
    Frame features of every method (--features.fhdof.*, --features.hofmbh.*, --features.seqslam.*, --features.cnn.*, --features.hands.*, --features.stack.*).
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> EvaluationFeatureOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> EvaluationFeatureOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> EvaluationFeatureOptions:
        ...
    def __eq__(self, arg0: EvaluationFeatureOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def cnn(self) -> CnnFeatureOptions:
        """
        the cnn options
        """
    @cnn.setter
    def cnn(self, arg1: CnnFeatureOptions) -> None:
        ...
    @property
    def fhdof(self) -> FhdofOptions:
        """
        the fhdof options
        """
    @fhdof.setter
    def fhdof(self, arg1: FhdofOptions) -> None:
        ...
    @property
    def hands(self) -> HandFeatureOptions:
        """
        the hands options
        """
    @hands.setter
    def hands(self, arg1: HandFeatureOptions) -> None:
        ...
    @property
    def hofmbh(self) -> HofMbhOptions:
        """
        the hofmbh options
        """
    @hofmbh.setter
    def hofmbh(self, arg1: HofMbhOptions) -> None:
        ...
    @property
    def seqslam(self) -> SeqslamDescriptorOptions:
        """
        the seqslam options
        """
    @seqslam.setter
    def seqslam(self, arg1: SeqslamDescriptorOptions) -> None:
        ...
    @property
    def stack(self) -> StackOptions:
        """
        the stack options
        """
    @stack.setter
    def stack(self, arg1: StackOptions) -> None:
        ...
class EvaluateOptions:
    """
    Options of the dataset evaluation (pipeline/evaluate_options.h; the --eval.* flags of artis_eval, matcher = its matcher flags); defaults are artis_eval's.
    """
    __hash__: typing.ClassVar[None] = None
    @staticmethod
    def fields() -> list:
        """
        Every field as (dotted path, type, documentation); type is int, float, bool, string, 'a|b|c' (the names of an enum) or '... list'.
        """
    @staticmethod
    def from_dict(d: dict) -> EvaluateOptions:
        """
        Defaults overlaid with a (partial, nested or dotted) dict; unknown keys, wrong types and bad enum names raise ValueError.
        """
    def __copy__(self) -> EvaluateOptions:
        ...
    def __deepcopy__(self, arg0: dict) -> EvaluateOptions:
        ...
    def __eq__(self, arg0: EvaluateOptions) -> bool:
        ...
    def __getstate__(self) -> str:
        ...
    def __init__(self, **kwargs) -> None:
        """
        Defaults, with the given fields (keyword = field name) set.
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, arg0: str) -> None:
        ...
    def check(self) -> tuple:
        """
        (ok, why): whether the options are valid, and why not.
        """
    def to_dict(self) -> typing.Any:
        """
        Every field as a nested dict (the keys of the JSON / YAML configs).
        """
    def to_json(self) -> str:
        """
        Every field as nested JSON text (what --config and the *_json arguments read).
        """
    @property
    def cache_dir(self) -> typing.Any:
        """
        feature cache folder (empty = OUT/cache)
        """
    @cache_dir.setter
    def cache_dir(self, arg1: typing.Any) -> None:
        ...
    @property
    def calibration(self) -> CalibrationOptions:
        """
        the calibration options
        """
    @calibration.setter
    def calibration(self, arg1: CalibrationOptions) -> None:
        ...
    @property
    def coverage(self) -> ClassCoverageOptions:
        """
        the coverage options
        """
    @coverage.setter
    def coverage(self, arg1: ClassCoverageOptions) -> None:
        ...
    @property
    def dataset(self) -> typing.Any:
        """
        dataset root (folder of task folders) or one task folder
        """
    @dataset.setter
    def dataset(self, arg1: typing.Any) -> None:
        ...
    @property
    def features(self) -> EvaluationFeatureOptions:
        """
        the features options
        """
    @features.setter
    def features(self, arg1: EvaluationFeatureOptions) -> None:
        ...
    @property
    def figures(self) -> typing.Any:
        """
        match plots per task and method: the first N pairs (-1 = all)
        """
    @figures.setter
    def figures(self, arg1: typing.Any) -> None:
        ...
    @property
    def frames(self) -> FrameEvaluationOptions:
        """
        the frames options
        """
    @frames.setter
    def frames(self, arg1: FrameEvaluationOptions) -> None:
        ...
    @property
    def matcher(self) -> MatcherOptions:
        """
        the matcher options
        """
    @matcher.setter
    def matcher(self, arg1: MatcherOptions) -> None:
        ...
    @property
    def methods(self) -> typing.Any:
        """
        matchers: fhdof, tpdf, seqslam, track
        """
    @methods.setter
    def methods(self, arg1: typing.Any) -> None:
        ...
    @property
    def online(self) -> typing.Any:
        """
        also run each pair through the on-line recognizer (anticipation metrics in pairs.csv)
        """
    @online.setter
    def online(self, arg1: typing.Any) -> None:
        ...
    @property
    def out_dir(self) -> typing.Any:
        """
        output folder (created)
        """
    @out_dir.setter
    def out_dir(self, arg1: typing.Any) -> None:
        ...
    @property
    def pairs(self) -> typing.Any:
        """
        pairs of runs: all (every ordered pair) or first-as-reference (all, first-as-reference)
        """
    @pairs.setter
    def pairs(self, arg1: typing.Any) -> None:
        ...
    @property
    def pipeline(self) -> PipelineOptions:
        """
        the pipeline options
        """
    @pipeline.setter
    def pipeline(self, arg1: PipelineOptions) -> None:
        ...
    @property
    def progress(self) -> typing.Any:
        """
        progress of pairs and extraction on stderr
        """
    @progress.setter
    def progress(self, arg1: typing.Any) -> None:
        ...
    @property
    def random_baseline(self) -> RandomBaselineOptions:
        """
        the random_baseline options
        """
    @random_baseline.setter
    def random_baseline(self, arg1: RandomBaselineOptions) -> None:
        ...
    @property
    def video(self) -> VideoSourceOptions:
        """
        the video options
        """
    @video.setter
    def video(self, arg1: VideoSourceOptions) -> None:
        ...
class EvaluationPlan:
    """
    The evaluation as independent tasks (pipeline/evaluation_plan.h)
    """
    @property
    def extraction_tasks(self) -> list[str]:
        ...
    @property
    def pair_tasks(self) -> list[str]:
        ...
    @property
    def pairs_stored(self) -> int:
        ...
class EvaluationReport:
    def classes_csv(self) -> str:
        """
        The text of classes.csv
        """
    def pairs_csv(self) -> str:
        """
        The text of pairs.csv
        """
    def summary_csv(self) -> str:
        """
        The text of summary.csv
        """
    @property
    def pairs_computed(self) -> int:
        ...
    @property
    def pairs_reused(self) -> int:
        ...
    @property
    def pairs_total(self) -> int:
        ...
    @property
    def tasks(self) -> int:
        ...
def action_correctness(predicted: list[str], labels: typing.Any) -> list[int]:
    """
    Per frame of predicted (action names, '' = none): 1 right, 0 wrong, -1 unlabelled.
    """
def approximate_rank_pooling_weights(T: int) -> numpy.ndarray[numpy.float64[m, 1]]:
    """
    Bilen's alpha_t = 2(T-t+1) - (T+1)(H_T - H_{t-1}), t = 1..T (1 when T = 1).
    """
def blas_info() -> str:
    """
    The optimised CBLAS this build uses for its GEMMs (e.g. "OpenBLAS 0.3.21 ... SkylakeX"), or "none" (Eigen's GEMM only).
    """
def cnn_features(frames: typing.Any, model: str = '', layer: str = '', options: typing.Any = None, start_frame: int = 0, end_frame: int = -1, stride: int = 1, progress: bool = False, **kwargs) -> numpy.ndarray[numpy.float32]:
    """
    CNN features of frames through cv::dnn -> (n, d) float32.
    
    frames: a video source (path, image folder, clip list .txt, list of paths, or
      an artis.VideoSource; start_frame/end_frame/stride apply to paths), or
      images: an (N, H, W, 3|4) / (N, H, W) uint8 array or a list of uint8 images
      (BGR, as OpenCV reads them).
    model: model file or bare name in model_dir() ('' = efficientnet_lite0.onnx).
    layer: output layer ('' = the global average pool: 'pool' in Lite0, 'pool5'
      in ResNet-152).
    options: a CnnFeatureOptions; further keyword arguments set its fields
      (e.g. batch_size=8, swap_rb=False, mean=(103.06, 115.90, 123.15)).
    Raises artis.IoError for missing/unreadable models, ValueError for unknown
    layers (listing existing ones) and bad options. The GIL is released.
    """
def cnn_layers(model: str = '', options: typing.Any = None, **kwargs) -> list[str]:
    """
    'name (type)' of every layer of a model as cv::dnn names them, to choose `layer`.
    """
def cosine_similarity(reference: numpy.ndarray, observation: numpy.ndarray, normalize: bool = True, k: float = 0.5, scope: str = 'global', population_std: bool = False, below_threshold_value: float = ...) -> tuple:
    """
    TPDF similarity: A = normalise(R) normalise(O)^T (m x n, rows =
    reference), threshold T = mean(A) + k std(A) over the whole matrix ("global",
    the paper), per reference row ("row") or per observation column ("column"),
    sample std unless population_std. Returns (A, thresholded A, thresholds)
    where entries below T are below_threshold_value.
    """
def coverage_areas(ref_labels: typing.Any, obs_labels: typing.Any, area_mode: str = 'class-union') -> list[CoverageArea]:
    """
    The ground-truth areas of two runs (coverage 0), e.g. for plotting.
    """
def detect_keypoints(image: numpy.ndarray, detector: str = 'fast', hessian_threshold: float = 100.0, n_octaves: int = 4, n_octave_layers: int = 3, fast_threshold: int = 10, max_keypoints: int = 5000) -> numpy.ndarray[numpy.float64]:
    """
    Keypoints of any supported detector as an (N, 6) float64 array
    [x, y, size, response, octave, class_id].
    
    detector: "surf" (ARTiS's own Fast-Hessian), "opencv-surf" (only where built
    with non-free xfeatures2d), "fast", "orb", "agast", "gftt". SURF uses
    hessian_threshold / n_octaves / n_octave_layers, FAST and AGAST
    fast_threshold, ORB and GFTT max_keypoints. Colour input is converted to
    gray with cvtColor BGR2GRAY first.
    """
def detect_surf(image: numpy.ndarray, hessian_threshold: float = 100.0, n_octaves: int = 4, n_octave_layers: int = 3) -> numpy.ndarray[numpy.float64]:
    """
    Fast-Hessian (SURF) keypoints, identical to OpenCV 4.6's
    xfeatures2d SURF::detect.
    
    image: uint8 array H x W (gray) or H x W x 3 (BGR) / x 4 (BGRA); colour is
    converted with cvtColor BGR2GRAY as OpenCV does.
    Returns an (N, 6) float64 array [x, y, size, response, octave, class_id]
    sorted like OpenCV (by response, descending); class_id is the sign of the
    Hessian trace (-1 for bright blobs, +1 for dark ones).
    Raises ValueError on bad options or images.
    """
def difference_matrix(reference: numpy.ndarray, observation: numpy.ndarray, metric: str = 'ssd', normalisation: str = 'dimension', num_threads: int = 0, gemm: str = 'auto') -> numpy.ndarray[numpy.float32]:
    """
    Difference matrix D (m x n float32) between reference (m x d) and
    observation (n x d) descriptors; rows = reference frames, lower = more similar.
    
    metric: "ssd" (the paper's sum of squared differences, via a GEMM) or
    "sad" (SeqSLAM). gemm: the SSD product's implementation, "auto" (OpenBLAS
    where the build has it, see artis.blas_info()), "eigen" or "blas". normalisation: D is divided by "dimension" (d, default),
    "reference_count" (m, OpenSeqSLAM) or "none". Raises ValueError on mismatched
    descriptor sizes, empty input or NaN/inf. Releases the GIL.
    """
def enhance_contrast(difference: numpy.ndarray, mode: str = 'square', window: int = 10, min_relative_std: float = 1e-06, subtract_min: bool = True, num_threads: int = 0) -> numpy.ndarray[numpy.float32]:
    """
    Local contrast enhancement (S - mean_W) / std_W (N-1 std) of a
    difference matrix (m x n).
    
    mode: "square" (the paper: (2h+1)^2 window, h = window // 2), "square_causal"
    (past observation columns only, for on-line use) or "reference_1d"
    (OpenSeqSLAM: rows i-h..i+h of column j). Windows are clipped at the edges;
    windows with std <= min_relative_std * std(S) give 0. subtract_min shifts the
    result so that its minimum is 0 (OpenSeqSLAM). Releases the GIL.
    """
def evaluate_anticipation(labels: typing.Any, current_actions: list[str], next_actions: list[str], announced: list[bool] = [], require_announced: bool = False, warmup_frames: int = 0) -> dict:
    """
    Anticipation metrics of an on-line run: labels (CSV path or list of
    (action, start, end)) of the observation; per frame the current and next action
    names ("" = none). Returns a dict: current_accuracy, num_transitions,
    num_anticipated, anticipation_rate, mean_frames_early, transitions (frame, from,
    to, announced_next, anticipated, frames_early), report.
    """
def evaluate_calibration(confidence: list[float], right: list[int], high_confidence: float = 0.9, bins: int = 10) -> CalibrationResult:
    """
    Calibration of a per-frame confidence: right per frame is 1, 0 or -1 (not counted). Returns a CalibrationResult (high_accuracy: fraction right among frames with confidence >= high_confidence; bins: the reliability table; expected_calibration_error).
    """
def evaluate_class_coverage(matches: numpy.ndarray, ref_labels: typing.Any, obs_labels: typing.Any, thresholds: typing.Any = None, fixed_threshold: float = 0.5, area_mode: str = 'class-union') -> ClassCoverageResult:
    """
    Class-coverage evaluation (the paper's): every class pair defines an area of frame pairs; coverage = matched points / min(segment lengths); hit = coverage > threshold; TP = within-class hits, FP = between-class hits, FN = within-class areas not hit.
    
    matches: (N, 2..4) array [obs_frame, ref_frame, score, ratio] (ref_frame -1 = no match).
    Labels are either a 1-D integer array of per-frame action ids (-1 = unlabelled), or a sequence of (action, start, end) or (action, start, end, action_id) tuples with inclusive frame bounds (action: a name or an integer id). Give both runs in the same form.
    thresholds: sweep thresholds (increasing; default 0, 0.05, ..., 1).
    area_mode: 'class-union' (default) or 'segment-pairs' for repeated classes.
    Returns a ClassCoverageResult.
    """
def evaluate_frames(matches: numpy.ndarray, ref_labels: typing.Any, obs_labels: typing.Any, true_alignment: typing.Any = None, count_unmatchable_frames: bool = False, frame_tolerance: int = 5) -> FrameEvaluationResult:
    """
    Frame-based evaluation: a match is correct when both frames carry the same action; precision over matches with both frames labelled, recall over labelled observation frames (whose action the reference shows, unless count_unmatchable_frames); with true_alignment (per observation frame the true reference frame, -1 = undefined) the absolute frame error.
    Labels are either a 1-D integer array of per-frame action ids (-1 = unlabelled), or a sequence of (action, start, end) or (action, start, end, action_id) tuples with inclusive frame bounds (action: a name or an integer id). Give both runs in the same form.
    Returns a FrameEvaluationResult.
    """
def evaluate_step_accuracy(matches: numpy.ndarray, ref_labels: typing.Any, obs_labels: typing.Any, fixed_threshold: float = 0.5, area_mode: str = 'class-union') -> StepAccuracyResult:
    """
    Per-frame step accuracy (labelled observation frames whose first matched reference frame carries their action; unmatched = wrong) and per-class scores (frame accuracy, precision, F1, and the class coverage of the within-class area with its hit at fixed_threshold).
    Labels are either a 1-D integer array of per-frame action ids (-1 = unlabelled), or a sequence of (action, start, end) or (action, start, end, action_id) tuples with inclusive frame bounds (action: a name or an integer id). Give both runs in the same form.
    Returns a StepAccuracyResult.
    """
def extract_features(source: typing.Any, method: str = 'fhdof', **kwargs) -> tuple:
    """
    Extracts one descriptor per frame of a video in memory.
    
    source: video file, image folder, clip list (.txt), 'cam:N', or a list of
      clips played back to back.
    method: 'fhdof' (default) or another registered method (feature_methods()).
    options (keywords): the method's options, keys as in the 'options' of the
      returned meta (fhdof: detector, hessian_threshold, grid_cols, grid_rows,
      working_width, working_height, patch_size, flow, flow_width, winsize,
      grid_resize, first_frame, ...);
      source: start_frame, end_frame, stride, allow_truncated; pipeline: threaded,
      queue_size; progress=True prints progress to stderr; cache_dir=DIR stores
      and reuses the features as HDF5 there (features/feature_cache.h). An HDF5
      feature file as source is read as it is (its method must match).
    Returns (features n x d float32, meta dict as load_features gives).
    Raises ValueError for bad options, artis.IoError for unreadable sources.
    """
def feature_histogram(keypoints: numpy.ndarray, frame_size: tuple[int, int], grid_cols: int = 64, grid_rows: int = 36, working_width: int = 960, working_height: int = 540, patch_size: int = 15, normalize: bool = False) -> numpy.ndarray[numpy.float32]:
    """
    Feature histogram (FH): keypoint counts per grid cell.
    
    keypoints: (N, >=2) array whose first two columns are x, y (e.g. the output
    of detect_surf); frame_size: (width, height) of the frame they were found in.
    A keypoint at (x, y) counts in cell (floor(x * grid_cols / width),
    floor(y * grid_rows / height)); points outside the frame are ignored.
    Returns a (grid_rows, grid_cols) float32 array. patch_size > 0 requires
    working_width == grid_cols * patch_size and working_height ==
    grid_rows * patch_size (the paper's 960 x 540 / 15 px / 64 x 36 reading);
    pass patch_size=0 to choose the grid freely.
    """
def feature_method_for(method: str) -> str:
    """
    The per-frame feature method a matcher consumes (tpdf -> 'cnn').
    """
def feature_methods() -> list[str]:
    """
    Names of the registered per-frame feature methods.
    """
def frame_actions(path: str, actions: list[str], num_frames: int = -1) -> numpy.ndarray[numpy.int32]:
    """
    Per-frame action ids (index into actions; -1 = unlabelled) of a label CSV.
    """
@typing.overload
def generate_task(options: SyntheticTaskOptions, out_dir: str, progress: bool = False) -> dict:
    """
    generate_task(options: SyntheticTaskOptions, out_dir, progress=False): as below, with every option available.
    """
@typing.overload
def generate_task(task: str = 'kallax', runs: int = 2, size: tuple[int, int] = (320, 180), seed: int = 0, out_dir: str = 'synthetic', fps: float = 30.0, persons: int = 3, min_step_frames: int = 60, max_step_frames: int = 120, min_gap_frames: int = 5, max_gap_frames: int = 20, noise: float = 3.0, codec: str = 'mp4v', progress: bool = False) -> dict:
    """
    Renders a synthetic task dataset into <out_dir>/<task>/ (videos, label CSVs, actions.txt, <run>.align.csv ground-truth alignment to run00, synth.json).
    Returns {'dir', 'actions', 'runs': [{'name', 'video', 'labels_path', 'align_path', 'num_frames', 'macro_order', 'person', 'labels': [(action, start, end)], 'alignment': int array (ref frame per frame, -1 idle)}]}.
    """
def have_opencv_surf() -> bool:
    """
    True when detector="opencv-surf" is available in this build.
    """
def library_version() -> str:
    """
    Version of the C++ library.
    """
def linear_time_warp_matches(ref_frames: int, obs_frames: int) -> numpy.ndarray[numpy.float64]:
    """
    The linear-time-warp baseline (the diagonal): observation frame j -> reference frame round(j (m - 1) / (n - 1)). Returns an (n, 4) match array [obs_frame, ref_frame, score, ratio] (score, ratio NaN).
    """
def list_images(folder: str) -> list[str]:
    """
    Images of a folder in natural order.
    """
def load_features(path: str) -> tuple:
    """
    Reads an HDF5 feature file: (features n x d float32, meta dict with method, options (dict), source, frame_count, fps, frame_width, frame_height, grid_cols, grid_rows, artis_version, extra (dict)). Raises artis.IoError naming the file when it is malformed.
    """
def load_task(folder: str) -> dict:
    """
    Load a task folder (actions.txt + <run>.<video> + <run>.csv) and validate its labels.
    """
def match_sequences(reference: numpy.ndarray, observation: numpy.ndarray, method: str = 'fhdof', options_json: str = '{}') -> dict:
    """
    Aligns two descriptor sequences (frames x dims float arrays) with
    the fhdof, seqslam or tpdf matcher (matching/matcher.h). options_json: a
    (partial) nested JSON object of matcher options, e.g.
    '{"fhdof": {"search": {"ds": 20}}}' (see matcher_options()). Returns a dict:
    matches (N, 4) [obs_frame, ref_frame (-1 = none), score, ratio], matrix (the
    enhanced difference or thresholded similarity, reference x observation),
    higher_is_better, frame offsets/step of the matrix, threshold, options, report.
    """
def matcher_options(options_json: str = '{}') -> str:
    """
    All matcher options (defaults overlaid with options_json) as nested JSON.
    """
def model_dir() -> str:
    """
    Folder bare model names resolve in.
    """
def plan_evaluation(options: EvaluateOptions) -> EvaluationPlan:
    """
    Checks the options, loads the dataset and plans the extraction and pair tasks
    """
def random_matches(ref_frames: int, obs_frames: int, seed: int = 1) -> numpy.ndarray[numpy.float64]:
    """
    The random-alignment baseline: every observation frame -> a uniform random reference frame (std::mt19937_64(seed), x mod m). Report it as the mean over a few seeds (artis_eval: seeds 1..5). Returns an (n, 4) match array.
    """
def rank_pool(X: numpy.ndarray, C: float = 1.0, epsilon: float = 0.1, nonlinearity: str = 'ssr', reverse: bool = True, solver: str = 'ceres', approximate_input: str = 'raw', solve_in_span: bool = True, tolerance: float = 1e-10, max_iterations: int = 100) -> numpy.ndarray[numpy.float32[m, 1]]:
    """
    Temporal rank pooling of one clip X (T x D) into a vector.
    
    VideoDarwin (solver="ceres"): time-varying mean, non-linearity ("ssr" signed
    square root, "none", "tanh", "root_expand"), row L2 normalisation, then the
    L2-regularised L2-loss epsilon-SVR without bias
    min_w 1/2 ||w||^2 + C sum_t max(0, |t - w.v_t| - epsilon)^2, solved with Ceres.
    reverse=True appends the solution on the reversed clip (2D entries).
    solver="approximate": Bilen's closed form sum_t alpha_t x_t on the raw frames
    (approximate_input="raw") or beta_t = 2t-T-1 on the preprocessed rows
    ("preprocessed"). Returns float32 (D or 2D; doubled dims for root_expand).
    """
def rank_pool_preprocess(X: numpy.ndarray, nonlinearity: str = 'ssr') -> numpy.ndarray[numpy.float64[m, n]]:
    """
    VideoDarwin steps 1-3 on X (T x D): time-varying mean, non-linearity, row L2 normalisation. Returns float64 T x D (T x 2D for root_expand).
    """
def rank_pool_sequence(X: numpy.ndarray, window: int = 30, stride: int = 1, include_last_window: bool = False, warm_start: bool = True, C: float = 1.0, epsilon: float = 0.1, nonlinearity: str = 'ssr', reverse: bool = True, solver: str = 'ceres', approximate_input: str = 'raw', solve_in_span: bool = True, tolerance: float = 1e-10, max_iterations: int = 100) -> numpy.ndarray[numpy.float32]:
    """
    Sliding-window rank pooling of X (n x D): row i pools frames
    [i*stride, i*stride + window). With stride 1 this is the paper's
    p_1 ... p_{n-W} (n - W rows; n - W + 1 with include_last_window). warm_start
    starts each window from the previous solution (sequential); without it the
    windows run in parallel. Other arguments as in rank_pool.
    """
def rank_svr(V: numpy.ndarray, C: float = 1.0, epsilon: float = 0.1, solve_in_span: bool = True, tolerance: float = 1e-10, max_iterations: int = 100) -> numpy.ndarray[numpy.float64[m, 1]]:
    """
    Ceres solve of min_w 1/2||w||^2 + C sum_t max(0, |t - w.v_t| - epsilon)^2 (t = 1..T) on given rows V (T x K). Returns float64 w (K).
    """
def read_actions(path: str) -> list[str]:
    """
    Read a task's actions.txt.
    """
def read_labels(path: str, actions: list[str] = [], num_frames: int = -1) -> list:
    """
    Read and validate a label CSV (action,start,end; inclusive). Returns a list of (action, start, end) sorted by start. Raises artis.IoError naming file and line.
    """
def reduce_evaluation(plan: EvaluationPlan, results: list[tuple[str, bool]], options: EvaluateOptions) -> EvaluationReport:
    """
    The reduce step: baselines, summaries and output files from the pair results (in plan order)
    """
def render_synthetic_frames(task: str, run: int, frames: list[int], size: tuple[int, int] = (320, 180), seed: int = 0, persons: int = 3, min_step_frames: int = 60, max_step_frames: int = 120, noise: float = 3.0) -> list:
    """
    Renders frames of one synthetic run without encoding (BGR uint8 arrays), bit-identical to what generate_task encodes with the same arguments.
    """
def resolve_model_path(path: str = '') -> str:
    """
    Absolute path of a model file (bare names looked up in model_dir()); raises IoError naming the paths tried.
    """
def run_evaluation(options: EvaluateOptions) -> EvaluationReport:
    """
    The whole evaluation in this process (as artis_eval)
    """
def run_extraction_task(task: str, options: EvaluateOptions) -> None:
    """
    Runs one extraction task (JSON from EvaluationPlan.extraction_tasks)
    """
def run_pair_task(task: str, options: EvaluateOptions) -> tuple[str, bool]:
    """
    Runs one pair task (JSON from EvaluationPlan.pair_tasks); returns (result JSON, reused)
    """
def save_features(path: str, features: numpy.ndarray, meta: dict = {}) -> None:
    """
    Writes features (n x d float32/float64) and meta (keys as load_features gives; options/extra as dict or JSON text; frame_count and artis_version are set by the library) to an HDF5 file, atomically.
    """
def seqslam_baseline(reference: numpy.ndarray, observation: numpy.ndarray, ds: int = 10, vmin: float = 0.8, vmax: float = 1.2, vstep: float = 0.1, rwindow: int = 10, exclusion_end_inclusive: bool = True, max_ratio: float = 1.0, placement: str = 'centred', velocity_aware_index: bool = False, window: int = 10) -> tuple:
    """
    The SeqSLAM baseline on SeqSLAM descriptors (m x d reference, n x d observation): SAD / m, 1-D contrast enhancement along the reference (R = window), centred search. Returns (matches (n, 4), enhanced matrix (m, n)).
    
    ds: trajectory length (ds + 1 observation frames; even for "centred").
    vmin, vmax, vstep: velocities searched (OpenSeqSLAM: 0.8, 0.9, ..., 1.2).
    rwindow: the second best lies outside +-rwindow/2 rows of the best;
    exclusion_end_inclusive=False gives the Python ports' [m-5, m+5).
    max_ratio: accept when best/second-best <= max_ratio (1.0 accepts every best
    trajectory; OpenSeqSLAM's demo uses 0.9; inf gives raw argmins).
    placement: "centred" (OpenSeqSLAM, needs ds/2 future frames) or "trailing"
    (causal: the trajectory ends at the current frame).
    velocity_aware_index: centred only, report the trajectory's row at the frame
    instead of OpenSeqSLAM's start + ds/2.
    Returns an (n, 4) float64 array [obs_frame, ref_frame (-1 = none), score,
    ratio]; score/ratio are NaN where the window does not fit.
    """
def seqslam_descriptor(image: numpy.ndarray, width: int = 64, height: int = 32, patch_size: int = 8, round_gray: bool = True, round_output: bool = True, resize: str = 'area', gray_weights: str = 'matlab') -> numpy.ndarray:
    """
    SeqSLAM baseline descriptor of one uint8 image (H x W gray, or
    H x W x 3 BGR / x 4 BGRA): gray, resized to width x height ("area" or
    "lanczos", skipped when already that size), every whole patch_size^2 patch
    -> 127 + round((P - mean)/std) (N-1 std, uint8 saturation, constant patch -> 0).
    gray_weights: "matlab" (rgb2gray's 0.2989/0.5870/0.1140, default) or "opencv".
    round_gray=False keeps unrounded double gray (the Python port of the reference
    file); round_output=False skips rounding.
    Returns a float32 vector of width * height values (row-major).
    """
def seqslam_search(difference: numpy.ndarray, ds: int = 10, vmin: float = 0.8, vmax: float = 1.2, vstep: float = 0.1, rwindow: int = 10, exclusion_end_inclusive: bool = True, max_ratio: float = 1.0, placement: str = 'centred', velocity_aware_index: bool = False, num_threads: int = 0) -> numpy.ndarray[numpy.float64]:
    """
    SeqSLAM trajectory search (OpenSeqSLAM doFindMatches semantics) on an enhanced difference matrix (m reference x n observation frames, lower = more similar, >= 0).
    
    ds: trajectory length (ds + 1 observation frames; even for "centred").
    vmin, vmax, vstep: velocities searched (OpenSeqSLAM: 0.8, 0.9, ..., 1.2).
    rwindow: the second best lies outside +-rwindow/2 rows of the best;
    exclusion_end_inclusive=False gives the Python ports' [m-5, m+5).
    max_ratio: accept when best/second-best <= max_ratio (1.0 accepts every best
    trajectory; OpenSeqSLAM's demo uses 0.9; inf gives raw argmins).
    placement: "centred" (OpenSeqSLAM, needs ds/2 future frames) or "trailing"
    (causal: the trajectory ends at the current frame).
    velocity_aware_index: centred only, report the trajectory's row at the frame
    instead of OpenSeqSLAM's start + ds/2.
    Returns an (n, 4) float64 array [obs_frame, ref_frame (-1 = none), score,
    ratio]; score/ratio are NaN where the window does not fit.
    """
def summarize_class_coverage(results: list[ClassCoverageResult]) -> CoverageSummary:
    """
    Micro-average (summed TP/FP/FN) over several ClassCoverageResults.
    """
def synthetic_task_actions(task: str) -> list[str]:
    """
    Action names of a synthetic task in reference order.
    """
def synthetic_tasks() -> list[str]:
    """
    Names of the built-in synthetic tasks (modelled on the paper's Table I).
    """
def temporal_consistency_search(similarity: numpy.ndarray, causal: bool = False, max_obs_step: int = 2, min_ref_step: int = 1, max_ref_step: int = 2, min_chain_length: int = 10, node_reward: float = 1.0, min_similarity: float = ..., fill_gaps: bool = True) -> tuple:
    """
    TPDF temporal-consistency search on a thresholded similarity matrix
    (m x n, rows = reference; non-candidates -inf). Returns (matches, chains):
    matches is (n, 4) [obs_frame, ref_frame, score, ratio] with ref_frame = -1 for
    no match; chains a list of (ref_frames, obs_frames, similarity) (empty when
    causal=True, which decides frame j from columns <= j only).
    """
def track_matches(matches: numpy.ndarray, obs_frames: int, ref_labels: typing.Any, actions: list[str] = [], ref_frames: int = -1) -> tuple:
    """
    Turns off-line matches into per-frame current and next actions with the on-line recognizer's action tracker (hysteresis, visited segments, next-action rule; default options). ref_frames: reference length (default: past the last label and match). Returns (current_actions, next_actions), lists of names ('' = none), for evaluate_anticipation.
    """
def track_sequence(reference: numpy.ndarray, observation: numpy.ndarray, ref_labels: typing.Any = None, actions: list[str] = [], options_json: str = '{}') -> dict:
    """
    The step tracker (tracking/step_tracker.h) over a whole observation.
    reference, observation: (frames, d) float arrays. ref_labels: a label CSV
    path or (action, start, end) tuples (None: jumps land anywhere). actions:
    the action list (empty: from the labels). options_json: matcher options
    JSON, the tracker's under "track", e.g. '{"track": {"emission": {"beta":
    3}}}'. Returns a dict: matches (n, 4) [obs_frame, ref_frame (-1 = none),
    score, ratio] on the off-line path, posterior (m, n) smoothed, none_posterior
    (1, n), online (the causal filter per frame: ref_frame, action_id,
    next_action_id, segment, confidence, none_probability, tempo,
    frames_to_next, action_probabilities (n, actions), evidence_action_id,
    evidence_margin, lagged_action_id, lagged_probability and
    lagged_confidence: with track.fixed_lag L > 0, entry t is frame t - L's
    smoothed action, its posterior and that times frame t's confidence factor,
    -1 / 0 before),
    actions, options.
    Releases the GIL.
    """
def write_labels(path: str, segments: list[tuple[str, int, int]]) -> None:
    """
    Write (action, start, end) segments as a label CSV, atomically.
    """
LINEAR_BASELINE: str = 'linear'
NO_MATCH: int = -1
RANDOM_BASELINE: str = 'random'
__version__: str = '0.1.0'
