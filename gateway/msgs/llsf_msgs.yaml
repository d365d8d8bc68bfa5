# The 2019 refbox wire contract (package llsf_msgs), written from the field numbers and types of
# robocup-logistics/rcll-refbox tag 2019, src/msgs/*.proto; the comments are ours. The build
# writes one FILE.proto per top-level key (gateway/protogen, rcll-protogen) into
# build/gateway/msgs/, and protoc compiles them. Per file: `import` (the files whose types it
# uses), `enums` (top-level), `messages`; per message: `type` (its MSG_TYPE: the CompType enum
# {COMP_ID = 2000; MSG_TYPE = type;} that every message sent on the wire carries), `enums`
# (nested) and `fields`, each one proto2 field line. A new file is also added to
# GATEWAY_MSG_FILES in gateway/CMakeLists.txt (rcll-protogen refuses a table and list that differ).

AttentionMessage:
  import: [Team]
  messages:
    AttentionMessage:
      type: 2
      fields:
        - required string message = 1
        - optional float time_to_show = 2  # seconds
        - optional Team team_color = 3  # set if it concerns one team only

BeaconSignal:
  import: [Time, Team, Pose2D]
  messages:
    # Sent by every robot (about 1 Hz) and by the refbox (number 0, team "LLSF").
    BeaconSignal:
      type: 1
      fields:
        - required Time time = 1  # sender's wall clock
        - required uint64 seq = 2
        - required uint32 number = 8  # robot number 1..3 (0: the refbox)
        - required string team_name = 4
        - required string peer_name = 5
        - optional Team team_color = 6  # teams must send it
        - optional Pose2D pose = 7

GameInfo:
  import: [Team]
  messages:
    # To controllers on connect: the teams the refbox knows.
    GameInfo:
      type: 81
      fields:
        - repeated string known_teams = 1
    # Controller: the team that plays a colour ("" clears it).
    SetTeamName:
      type: 82
      fields:
        - required string team_name = 1
        - required Team team_color = 2

GameState:
  import: [Time]
  messages:
    GameState:
      type: 20
      enums:
        State:
          - INIT = 0
          - WAIT_START = 1
          - RUNNING = 2
          - PAUSED = 3
        Phase:
          - PRE_GAME = 0
          - SETUP = 10
          - EXPLORATION = 20
          - PRODUCTION = 30
          - POST_GAME = 40
      fields:
        - required Time game_time = 1  # time of the current phase
        - required State state = 3
        - required Phase phase = 4
        - optional uint32 points_cyan = 5
        - optional string team_cyan = 6
        - optional uint32 points_magenta = 8
        - optional string team_magenta = 9
    SetGameState:
      type: 21
      fields:
        - required GameState.State state = 1
    SetGamePhase:
      type: 22
      fields:
        - required GameState.Phase phase = 1
    RandomizeField:
      type: 23
      fields: []

MachineCommands:
  import: [MachineInfo]
  enums:
    MachineState:
      - IDLE = 1
      - AVAILABLE = 2
      - PROCESSED = 3
      - DELIVERED = 4
      - RETRIEVED = 5
      - RESET = 6
  messages:
    # Controller (TCP only): set a machine's state.
    SetMachineState:
      type: 17
      fields:
        - required string machine_name = 1
        - required MachineState state = 2
    # Controller (TCP only): one more base on a ring station's slide.
    MachineAddBase:
      type: 18
      fields:
        - required string machine_name = 1
    # Controller (TCP only): set a machine's signal lights.
    SetMachineLights:
      type: 19
      fields:
        - required string machine_name = 1
        - repeated LightSpec lights = 2

MachineDescription:
  enums:
    # Operations of the cap station.
    CSOp:
      - RETRIEVE_CAP = 1
      - MOUNT_CAP = 2
    # Operations of the storage station.
    SSOp:
      - STORE = 1
      - RETRIEVE = 2

MachineInfo:
  import: [Pose2D, ProductColor, Team, Zone, MachineInstructions]
  enums:
    LightColor:
      - RED = 0
      - YELLOW = 1
      - GREEN = 2
    LightState:
      - OFF = 0
      - ON = 1
      - BLINK = 2
    ExplorationState:
      - NO_REPORT = 0
      - CORRECT_REPORT = 1
      - WRONG_REPORT = 2
  messages:
    LightSpec:
      type: 10
      fields:
        - required LightColor color = 1
        - required LightState state = 2
    Machine:
      type: 12
      fields:
        - required string name = 1
        - optional string type = 2
        - optional string state = 3  # IDLE, BROKEN, PREPARED, ...; "" outside PRODUCTION on team peers
        - optional Team team_color = 10
        - repeated LightSpec lights = 7  # restricted (controllers)
        - optional Pose2D pose = 8
        - optional Zone zone = 11
        - optional bool correctly_reported = 9
        - 'optional uint32 loaded_with = 13 [default = 0]'  # restricted
        - repeated RingColor ring_colors = 14
        - optional PrepareInstructionBS instruction_bs = 16  # restricted
        - optional PrepareInstructionDS instruction_ds = 17
        - optional PrepareInstructionRS instruction_rs = 18
        - optional PrepareInstructionCS instruction_cs = 19
        - optional uint32 rotation = 20  # degrees 0..360
        - optional ExplorationState exploration_rotation_state = 21  # restricted
        - optional ExplorationState exploration_zone_state = 22  # restricted
    MachineInfo:
      type: 13
      fields:
        - repeated Machine machines = 1
        - optional Team team_color = 2  # set on a team peer

MachineInstructions:
  import: [MachineDescription, ProductColor, Team]
  enums:
    MachineSide:
      - INPUT = 1
      - OUTPUT = 2
  messages:
    PrepareInstructionBS:
      fields:
        - required MachineSide side = 1
        - required BaseColor color = 2
    PrepareInstructionDS:
      fields:
        - reserved 1  # was the gate
        - required uint32 order_id = 2
    PrepareInstructionSS:
      fields:
        - required SSOp operation = 1
    PrepareInstructionRS:
      fields:
        - required RingColor ring_color = 1
    PrepareInstructionCS:
      fields:
        - required CSOp operation = 1
    # Team peer only: prepare an IDLE machine of the team (PRODUCTION, RUNNING).
    PrepareMachine:
      type: 101
      fields:
        - required Team team_color = 1
        - required string machine = 2
        - optional PrepareInstructionBS instruction_bs = 4
        - optional PrepareInstructionDS instruction_ds = 5
        - optional PrepareInstructionRS instruction_rs = 6
        - optional PrepareInstructionCS instruction_cs = 7
        - optional PrepareInstructionSS instruction_ss = 8
    # Team peer only: the machine goes BROKEN.
    ResetMachine:
      type: 104
      fields:
        - required Team team_color = 1
        - required string machine = 2

MachineReport:
  import: [Team, Zone]
  messages:
    MachineReportEntry:
      type: 60
      fields:
        - optional string name = 1
        - optional string type = 2
        - optional Zone zone = 3
        - optional uint32 rotation = 4  # degrees 0..360
    # Team -> refbox in EXPLORATION.
    MachineReport:
      type: 61
      fields:
        - required Team team_color = 2
        - repeated MachineReportEntry machines = 1
    # Refbox -> team in EXPLORATION, every second.
    MachineReportInfo:
      type: 62
      fields:
        - repeated string reported_machines = 1
        - required Team team_color = 2

OrderInfo:
  import: [Team, Time, ProductColor]
  messages:
    UnconfirmedDelivery:
      type: 45
      fields:
        - required uint32 id = 1
        - required Team team = 2
        - required Time delivery_time = 3
    Order:
      type: 42
      enums:
        Complexity:
          - C0 = 0
          - C1 = 1
          - C2 = 2
          - C3 = 3
      fields:
        - required uint32 id = 1
        - required Complexity complexity = 2
        - required BaseColor base_color = 3
        - repeated RingColor ring_colors = 4
        - required CapColor cap_color = 5
        - required uint32 quantity_requested = 6
        - required uint32 quantity_delivered_cyan = 7
        - required uint32 quantity_delivered_magenta = 8
        - required uint32 delivery_period_begin = 9  # production seconds
        - required uint32 delivery_period_end = 10
        - required uint32 delivery_gate = 11  # 0: any
        - repeated UnconfirmedDelivery unconfirmed_deliveries = 12
        - optional bool competitive = 13
    OrderInfo:
      type: 41
      fields:
        - repeated Order orders = 1
    # Controller: count a delivery of the order for the team (referee decision).
    SetOrderDelivered:
      type: 43
      fields:
        - required Team team_color = 1
        - required uint32 order_id = 2
    # Controller: confirm (or reject) an unconfirmed delivery.
    ConfirmDelivery:
      type: 46
      fields:
        - required uint32 delivery_id = 1
        - required bool correct = 2

Pose2D:
  import: [Time]
  messages:
    # Pose in the field frame: metres and radians, with the time it was measured.
    Pose2D:
      fields:
        - required Time timestamp = 1
        - required float x = 2
        - required float y = 3
        - required float ori = 4

ProductColor:
  enums:
    RingColor:
      - RING_BLUE = 1
      - RING_GREEN = 2
      - RING_ORANGE = 3
      - RING_YELLOW = 4
    BaseColor:
      - BASE_RED = 1
      - BASE_BLACK = 2
      - BASE_SILVER = 3
    CapColor:
      - CAP_BLACK = 1
      - CAP_GREY = 2

RingInfo:
  import: [ProductColor]
  messages:
    Ring:
      fields:
        - required RingColor ring_color = 1
        - required uint32 raw_material = 2  # additional bases the ring costs
    RingInfo:
      type: 110
      fields:
        - repeated Ring rings = 1

RobotCommands:
  import: [Team]
  messages:
    # Controller: robot into (true) or out of (false) maintenance.
    SetRobotMaintenance:
      type: 91
      fields:
        - required uint32 robot_number = 1
        - required bool maintenance = 3
        - required Team team_color = 4

RobotInfo:
  import: [Time, Pose2D, Team]
  enums:
    RobotState:
      - ACTIVE = 1
      - MAINTENANCE = 2
      - DISQUALIFIED = 3
  messages:
    Robot:
      type: 31
      fields:
        - required string name = 1
        - required string team = 2
        - required Team team_color = 12
        - required uint32 number = 7
        - required string host = 3
        - required Time last_seen = 4
        - optional Pose2D pose = 6
        - optional Pose2D vision_pose = 11
        - optional RobotState state = 8
        - 'optional float maintenance_time_remaining = 9 [default = 0.0]'
        - optional uint32 maintenance_cycles = 10
    RobotInfo:
      type: 30
      fields:
        - repeated Robot robots = 1

SimTimeSync:
  import: [Time]
  messages:
    # From a simulator to the refbox over TCP (only with the refbox's simulation/time-sync): the
    # simulation's clock. The bench refuses it: its lockstep clock is the game's time.
    SimTimeSync:
      type: 327
      fields:
        - required Time sim_time = 1
        - required float real_time_factor = 2
        - required bool paused = 3

Team:
  enums:
    # Team colour of robots, machines and messages.
    Team:
      - CYAN = 0
      - MAGENTA = 1

Time:
  messages:
    # A point in time (seconds since the Unix epoch, UTC) or a duration.
    Time:
      fields:
        - required int64 sec = 1
        - required int64 nsec = 2

VersionInfo:
  messages:
    VersionInfo:
      type: 3
      fields:
        - required uint32 version_major = 1
        - required uint32 version_minor = 2
        - required uint32 version_micro = 3
        - required string version_string = 4

WorkpieceInfo:
  import: [Team, ProductColor]
  messages:
    # A barcode scan at a machine (scanner or simulator -> refbox, any channel). The bench refuses
    # it: its own machines scan every workpiece (the sim is the field).
    Workpiece:
      type: 55
      fields:
        - required uint32 id = 1
        - required string at_machine = 2  # the machine that saw it
        - optional bool visible = 3  # still visible there
        - optional Team team_color = 4
        - optional BaseColor base_color = 5
        - repeated RingColor ring_colors = 6
        - optional CapColor cap_color = 7
    # The refbox's known workpieces, over TCP every 2 s (only with workpiece-tracking/broadcast).
    WorkpieceInfo:
      type: 56
      fields:
        - repeated Workpiece workpieces = 1
    # A ring mounted on a scanned workpiece (-> refbox). Refused like Workpiece.
    WorkpieceAddRing:
      type: 57
      fields:
        - required uint32 id = 1
        - required RingColor ring_color = 2

Zone:
  enums:
    # Field zones: cyan half C_Zxy = 10x+y, magenta half M_Zxy = 1000+10x+y (x 1..7, y 1..8).
    Zone:
      - C_Z11 = 11
      - C_Z12 = 12
      - C_Z13 = 13
      - C_Z14 = 14
      - C_Z15 = 15
      - C_Z16 = 16
      - C_Z17 = 17
      - C_Z18 = 18
      - C_Z21 = 21
      - C_Z22 = 22
      - C_Z23 = 23
      - C_Z24 = 24
      - C_Z25 = 25
      - C_Z26 = 26
      - C_Z27 = 27
      - C_Z28 = 28
      - C_Z31 = 31
      - C_Z32 = 32
      - C_Z33 = 33
      - C_Z34 = 34
      - C_Z35 = 35
      - C_Z36 = 36
      - C_Z37 = 37
      - C_Z38 = 38
      - C_Z41 = 41
      - C_Z42 = 42
      - C_Z43 = 43
      - C_Z44 = 44
      - C_Z45 = 45
      - C_Z46 = 46
      - C_Z47 = 47
      - C_Z48 = 48
      - C_Z51 = 51
      - C_Z52 = 52
      - C_Z53 = 53
      - C_Z54 = 54
      - C_Z55 = 55
      - C_Z56 = 56
      - C_Z57 = 57
      - C_Z58 = 58
      - C_Z61 = 61
      - C_Z62 = 62
      - C_Z63 = 63
      - C_Z64 = 64
      - C_Z65 = 65
      - C_Z66 = 66
      - C_Z67 = 67
      - C_Z68 = 68
      - C_Z71 = 71
      - C_Z72 = 72
      - C_Z73 = 73
      - C_Z74 = 74
      - C_Z75 = 75
      - C_Z76 = 76
      - C_Z77 = 77
      - C_Z78 = 78
      - M_Z11 = 1011
      - M_Z12 = 1012
      - M_Z13 = 1013
      - M_Z14 = 1014
      - M_Z15 = 1015
      - M_Z16 = 1016
      - M_Z17 = 1017
      - M_Z18 = 1018
      - M_Z21 = 1021
      - M_Z22 = 1022
      - M_Z23 = 1023
      - M_Z24 = 1024
      - M_Z25 = 1025
      - M_Z26 = 1026
      - M_Z27 = 1027
      - M_Z28 = 1028
      - M_Z31 = 1031
      - M_Z32 = 1032
      - M_Z33 = 1033
      - M_Z34 = 1034
      - M_Z35 = 1035
      - M_Z36 = 1036
      - M_Z37 = 1037
      - M_Z38 = 1038
      - M_Z41 = 1041
      - M_Z42 = 1042
      - M_Z43 = 1043
      - M_Z44 = 1044
      - M_Z45 = 1045
      - M_Z46 = 1046
      - M_Z47 = 1047
      - M_Z48 = 1048
      - M_Z51 = 1051
      - M_Z52 = 1052
      - M_Z53 = 1053
      - M_Z54 = 1054
      - M_Z55 = 1055
      - M_Z56 = 1056
      - M_Z57 = 1057
      - M_Z58 = 1058
      - M_Z61 = 1061
      - M_Z62 = 1062
      - M_Z63 = 1063
      - M_Z64 = 1064
      - M_Z65 = 1065
      - M_Z66 = 1066
      - M_Z67 = 1067
      - M_Z68 = 1068
      - M_Z71 = 1071
      - M_Z72 = 1072
      - M_Z73 = 1073
      - M_Z74 = 1074
      - M_Z75 = 1075
      - M_Z76 = 1076
      - M_Z77 = 1077
      - M_Z78 = 1078

