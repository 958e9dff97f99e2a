"""Contains all the data models used in inputs/outputs"""

from .anthropometry import Anthropometry
from .batch_item import BatchItem
from .batch_request import BatchRequest
from .batch_response import BatchResponse
from .bounds import Bounds
from .bounds_left_type_0 import BoundsLeftType0
from .bounds_left_type_0_additional_property import BoundsLeftType0AdditionalProperty
from .bounds_right_type_0 import BoundsRightType0
from .bounds_right_type_0_additional_property import BoundsRightType0AdditionalProperty
from .case_risk import CaseRisk
from .coordinate import Coordinate
from .coordinate_values import CoordinateValues
from .criterion_name import CriterionName
from .emg_bound_relaxed import EmgBoundRelaxed
from .emg_channel_use import EmgChannelUse
from .emg_manifest_dto import EmgManifestDto
from .emg_manifest_dto_channels import EmgManifestDtoChannels
from .emg_manifest_dto_channels_additional_property import EmgManifestDtoChannelsAdditionalProperty
from .emg_max_dto import EmgMaxDto
from .emg_max_entry import EmgMaxEntry
from .emg_processing import EmgProcessing
from .emg_processing_channel_max import EmgProcessingChannelMax
from .emg_recording_dto import EmgRecordingDto
from .emg_session_used import EmgSessionUsed
from .emg_source import EmgSource
from .emg_track import EmgTrack
from .emg_trial_result import EmgTrialResult
from .emg_trial_result_activation import EmgTrialResultActivation
from .emg_upload_input import EmgUploadInput
from .emg_upload_input_files import EmgUploadInputFiles
from .emg_use import EmgUse
from .emg_used import EmgUsed
from .equations import Equations
from .field import Field
from .field_problem import FieldProblem
from .file_source import FileSource
from .file_units import FileUnits
from .force_risk import ForceRisk
from .geometry_body import GeometryBody
from .geometry_muscle import GeometryMuscle
from .group import Group
from .group_factors import GroupFactors
from .health import Health
from .injury_risk_request import InjuryRiskRequest
from .injury_risk_response import InjuryRiskResponse
from .leg_geometry import LegGeometry
from .leg_geometry_request import LegGeometryRequest
from .load_body import LoadBody
from .load_case_request import LoadCaseRequest
from .load_case_request_emg_type_0 import LoadCaseRequestEmgType0
from .load_input import LoadInput
from .model_convention import ModelConvention
from .model_coordinate import ModelCoordinate
from .model_info import ModelInfo
from .model_info_conventions import ModelInfoConventions
from .model_muscle import ModelMuscle
from .model_posture import ModelPosture
from .model_postures import ModelPostures
from .moment_arm_request import MomentArmRequest
from .moment_arm_response import MomentArmResponse
from .moment_arm_result import MomentArmResult
from .moment_arm_result_length_m import MomentArmResultLengthM
from .moment_arm_result_moment_arm_m import MomentArmResultMomentArmM
from .moment_risk import MomentRisk
from .muscle_force import MuscleForce
from .mvc_forces import MvcForces
from .mvc_forces_given import MvcForcesGiven
from .peak_from import PeakFrom
from .pedal import Pedal
from .per_side_b_tree_map_string_f64 import PerSideBTreeMapStringF64
from .per_side_b_tree_map_string_f64_left import PerSideBTreeMapStringF64Left
from .per_side_b_tree_map_string_f64_right import PerSideBTreeMapStringF64Right
from .per_side_coordinate_values import PerSideCoordinateValues
from .per_side_coordinate_values_left import PerSideCoordinateValuesLeft
from .per_side_coordinate_values_right import PerSideCoordinateValuesRight
from .per_side_emg_leg import PerSideEmgLeg
from .per_side_emg_leg_left import PerSideEmgLegLeft
from .per_side_emg_leg_right import PerSideEmgLegRight
from .per_side_joint_forces import PerSideJointForces
from .per_side_joint_forces_left import PerSideJointForcesLeft
from .per_side_joint_forces_right import PerSideJointForcesRight
from .per_side_model_posture import PerSideModelPosture
from .per_side_model_posture_left import PerSideModelPostureLeft
from .per_side_model_posture_right import PerSideModelPostureRight
from .per_side_plate_reactions import PerSidePlateReactions
from .per_side_plate_reactions_left import PerSidePlateReactionsLeft
from .per_side_plate_reactions_right import PerSidePlateReactionsRight
from .per_side_seat_reactions import PerSideSeatReactions
from .per_side_seat_reactions_left import PerSideSeatReactionsLeft
from .per_side_seat_reactions_right import PerSideSeatReactionsRight
from .population import Population
from .prediction import Prediction
from .prediction_fields import PredictionFields
from .problem import Problem
from .profile_page import ProfilePage
from .profile_selector_type_0 import ProfileSelectorType0
from .profile_used import ProfileUsed
from .risk_case import RiskCase
from .run_progress import RunProgress
from .run_subject_outcome import RunSubjectOutcome
from .scaled_subject import ScaledSubject
from .seat_model import SeatModel
from .seed_convention import SeedConvention
from .seed_posture import SeedPosture
from .segment_lengths import SegmentLengths
from .segments_cm import SegmentsCm
from .session import Session
from .session_emg import SessionEmg
from .session_emg_additional_property import SessionEmgAdditionalProperty
from .session_emg_max import SessionEmgMax
from .session_input import SessionInput
from .session_input_emg import SessionInputEmg
from .session_input_emg_additional_property import SessionInputEmgAdditionalProperty
from .session_input_emg_max import SessionInputEmgMax
from .session_page import SessionPage
from .side import Side
from .solver_info import SolverInfo
from .solver_stage import SolverStage
from .strength import Strength
from .strength_muscles import StrengthMuscles
from .strength_profile import StrengthProfile
from .subject import Subject
from .subject_input import SubjectInput
from .subject_page import SubjectPage
from .support_model import SupportModel
from .task import Task
from .task_request import TaskRequest
from .task_request_emg_type_0 import TaskRequestEmgType0
from .token_created import TokenCreated
from .token_info import TokenInfo
from .token_input import TokenInput
from .token_list import TokenList
from .trial_dto import TrialDto
from .tuned_group_factors import TunedGroupFactors
from .tuning_anthropometry import TuningAnthropometry
from .tuning_channel import TuningChannel
from .tuning_channel_muscle_activations import TuningChannelMuscleActivations
from .tuning_condition import TuningCondition
from .tuning_condition_emg_type_0 import TuningConditionEmgType0
from .tuning_options import TuningOptions
from .tuning_request import TuningRequest
from .tuning_request_emg_max import TuningRequestEmgMax
from .tuning_request_study_type_0 import TuningRequestStudyType0
from .tuning_result import TuningResult
from .tuning_run import TuningRun

__all__ = (
    "Anthropometry",
    "BatchItem",
    "BatchRequest",
    "BatchResponse",
    "Bounds",
    "BoundsLeftType0",
    "BoundsLeftType0AdditionalProperty",
    "BoundsRightType0",
    "BoundsRightType0AdditionalProperty",
    "CaseRisk",
    "Coordinate",
    "CoordinateValues",
    "CriterionName",
    "EmgBoundRelaxed",
    "EmgChannelUse",
    "EmgManifestDto",
    "EmgManifestDtoChannels",
    "EmgManifestDtoChannelsAdditionalProperty",
    "EmgMaxDto",
    "EmgMaxEntry",
    "EmgProcessing",
    "EmgProcessingChannelMax",
    "EmgRecordingDto",
    "EmgSessionUsed",
    "EmgSource",
    "EmgTrack",
    "EmgTrialResult",
    "EmgTrialResultActivation",
    "EmgUploadInput",
    "EmgUploadInputFiles",
    "EmgUse",
    "EmgUsed",
    "Equations",
    "Field",
    "FieldProblem",
    "FileSource",
    "FileUnits",
    "ForceRisk",
    "GeometryBody",
    "GeometryMuscle",
    "Group",
    "GroupFactors",
    "Health",
    "InjuryRiskRequest",
    "InjuryRiskResponse",
    "LegGeometry",
    "LegGeometryRequest",
    "LoadBody",
    "LoadCaseRequest",
    "LoadCaseRequestEmgType0",
    "LoadInput",
    "ModelConvention",
    "ModelCoordinate",
    "ModelInfo",
    "ModelInfoConventions",
    "ModelMuscle",
    "ModelPosture",
    "ModelPostures",
    "MomentArmRequest",
    "MomentArmResponse",
    "MomentArmResult",
    "MomentArmResultLengthM",
    "MomentArmResultMomentArmM",
    "MomentRisk",
    "MuscleForce",
    "MvcForces",
    "MvcForcesGiven",
    "PeakFrom",
    "Pedal",
    "PerSideBTreeMapStringF64",
    "PerSideBTreeMapStringF64Left",
    "PerSideBTreeMapStringF64Right",
    "PerSideCoordinateValues",
    "PerSideCoordinateValuesLeft",
    "PerSideCoordinateValuesRight",
    "PerSideEmgLeg",
    "PerSideEmgLegLeft",
    "PerSideEmgLegRight",
    "PerSideJointForces",
    "PerSideJointForcesLeft",
    "PerSideJointForcesRight",
    "PerSideModelPosture",
    "PerSideModelPostureLeft",
    "PerSideModelPostureRight",
    "PerSidePlateReactions",
    "PerSidePlateReactionsLeft",
    "PerSidePlateReactionsRight",
    "PerSideSeatReactions",
    "PerSideSeatReactionsLeft",
    "PerSideSeatReactionsRight",
    "Population",
    "Prediction",
    "PredictionFields",
    "Problem",
    "ProfilePage",
    "ProfileSelectorType0",
    "ProfileUsed",
    "RiskCase",
    "RunProgress",
    "RunSubjectOutcome",
    "ScaledSubject",
    "SeatModel",
    "SeedConvention",
    "SeedPosture",
    "SegmentLengths",
    "SegmentsCm",
    "Session",
    "SessionEmg",
    "SessionEmgAdditionalProperty",
    "SessionEmgMax",
    "SessionInput",
    "SessionInputEmg",
    "SessionInputEmgAdditionalProperty",
    "SessionInputEmgMax",
    "SessionPage",
    "Side",
    "SolverInfo",
    "SolverStage",
    "Strength",
    "StrengthMuscles",
    "StrengthProfile",
    "Subject",
    "SubjectInput",
    "SubjectPage",
    "SupportModel",
    "Task",
    "TaskRequest",
    "TaskRequestEmgType0",
    "TokenCreated",
    "TokenInfo",
    "TokenInput",
    "TokenList",
    "TrialDto",
    "TunedGroupFactors",
    "TuningAnthropometry",
    "TuningChannel",
    "TuningChannelMuscleActivations",
    "TuningCondition",
    "TuningConditionEmgType0",
    "TuningOptions",
    "TuningRequest",
    "TuningRequestEmgMax",
    "TuningRequestStudyType0",
    "TuningResult",
    "TuningRun",
)
