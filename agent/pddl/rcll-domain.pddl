; The RCLL production domain of the rcll-bench agent (cx-agent-2019.md section 4).
;
; Used during execution, not for planning: the plan library builds short plans from these
; operators, the action model decides executability from the preconditions and applies the
; effects. Effects on the sensed predicates mps-state and location-locked are held until the
; refbox / lock executor confirms them (see agent/pddl/action_model.h).
;
; Differences from the 2019 original, on purpose:
; - wp-put-slide-cc: the malformed (not (mps-state BROKEN)) is (not (mps-state ?m BROKEN)).
; - location-lock/unlock: the undeclared type `side` is mps-side.
; - spawn-wp, ss-store-wp: effects name the parameter ?wp, not a literal `wp`.
; - ss-retrieve-c0: no unbound ?r.
; - reset-mps: a real precondition (self) instead of a tautology.
; - wp-get: only from a machine that is READY-AT-OUTPUT (the original took from any state).
; - wp-put: only onto an IDLE machine (the refbox clears the input of a machine going
;   WAIT-IDLE -> IDLE, and a machine still holding a product breaks on a second one).
; - wait: waits where the robot is (?at ?side), not only at a waitpoint.
; - bs-dispense, fulfill-order-*, cs-*: stale prepared-* facts are deleted by the process step.
; - The sides INPUT, OUTPUT, WAIT are constants, so the file stands alone.
; - Numeric order windows (delivery-begin/end) are left to the executive.
(define (domain rcll-production)
  (:requirements :strips :typing :negative-preconditions :equality :disjunctive-preconditions
                 :conditional-effects)

  (:types
    robot team-color - object
    location - object
    waitpoint mps - location
    mps-typename mps-statename mps-side - object
    base-color cap-color ring-color - object
    ds-gate cs-operation ss-operation - object
    order order-complexity-value - object
    workpiece - object
    cap-carrier - workpiece
    shelf-spot ring-num zone - object
    token - object
    master-token - token)

  (:constants
    START - location
    BS CS DS RS SS - mps-typename
    IDLE BROKEN PREPARED PROCESSING PROCESSED WAIT-IDLE READY-AT-OUTPUT DOWN - mps-statename
    INPUT OUTPUT WAIT - mps-side
    CYAN MAGENTA - team-color
    BASE_NONE BASE_RED BASE_BLACK BASE_SILVER BASE_CLEAR - base-color
    CAP_NONE CAP_BLACK CAP_GREY - cap-color
    RING_NONE RING_BLUE RING_GREEN RING_ORANGE RING_YELLOW - ring-color
    GATE-1 GATE-2 GATE-3 - ds-gate
    RETRIEVE_CAP MOUNT_CAP - cs-operation
    RETRIEVE - ss-operation
    C0 C1 C2 C3 - order-complexity-value
    LEFT MIDDLE RIGHT - shelf-spot
    NA ZERO ONE TWO THREE - ring-num)

  (:predicates
    ; robots
    (self ?r - robot)
    (at ?r - robot ?m - location ?side - mps-side)
    (holding ?r - robot ?wp - workpiece)
    (can-hold ?r - robot)
    (entered-field ?r - robot)
    (robot-waiting ?r - robot)
    ; machines
    (mps-type ?m - mps ?t - mps-typename)
    (mps-state ?m - mps ?s - mps-statename)          ; sensed (refbox MachineInfo)
    (mps-team ?m - mps ?col - team-color)
    (mps-side-free ?m - mps ?side - mps-side)
    (bs-prepared-color ?m - mps ?col - base-color)
    (bs-prepared-side ?m - mps ?side - mps-side)
    (cs-can-perform ?m - mps ?op - cs-operation)
    (cs-prepared-for ?m - mps ?op - cs-operation)
    (cs-buffered ?m - mps ?col - cap-color)
    (cs-color ?m - mps ?col - cap-color)
    (cs-free ?m - mps)
    (ss-prepared-for ?m - mps ?op - ss-operation ?wp - workpiece)
    (ss-initialized ?m - mps)
    (ss-stored-wp ?m - mps ?wp - workpiece)
    (rs-prepared-color ?m - mps ?col - ring-color)
    (rs-ring-spec ?m - mps ?col - ring-color ?cost - ring-num)   ; refbox RingInfo
    (rs-filled-with ?m - mps ?n - ring-num)
    (rs-sub ?minuend ?subtrahend ?difference - ring-num)         ; static table
    (rs-inc ?summand ?sum - ring-num)                            ; static table
    (ds-prepared-order ?m - mps ?ord - order)
    ; orders (refbox OrderInfo)
    (order-complexity ?ord - order ?com - order-complexity-value)
    (order-base-color ?ord - order ?col - base-color)
    (order-ring1-color ?ord - order ?col - ring-color)
    (order-ring2-color ?ord - order ?col - ring-color)
    (order-ring3-color ?ord - order ?col - ring-color)
    (order-cap-color ?ord - order ?col - cap-color)
    (order-fulfilled ?ord - order)
    (order-gate ?ord - order ?gate - ds-gate)
    ; workpieces
    (wp-unused ?wp - workpiece)
    (wp-usable ?wp - workpiece)
    (wp-at ?wp - workpiece ?m - mps ?side - mps-side)
    (wp-base-color ?wp - workpiece ?col - base-color)
    (wp-ring1-color ?wp - workpiece ?col - ring-color)
    (wp-ring2-color ?wp - workpiece ?col - ring-color)
    (wp-ring3-color ?wp - workpiece ?col - ring-color)
    (wp-cap-color ?wp - workpiece ?col - cap-color)
    (wp-on-shelf ?wp - workpiece ?m - mps ?spot - shelf-spot)
    (wp-spawned-for ?wp - workpiece ?r - robot)
    (spot-free ?m - mps ?spot - shelf-spot)
    ; coordination
    (locked ?name - object)
    (location-locked ?m - mps ?side - mps-side))      ; sensed (lock executor)

  ; ---------------------------------------------------------------- robot motion
  (:action enter-field
    :parameters (?r - robot ?team-color - team-color)
    :precondition (and (self ?r) (robot-waiting ?r))
    :effect (and (entered-field ?r) (not (robot-waiting ?r)) (at ?r START INPUT)))

  (:action move
    :parameters (?r - robot ?from - location ?from-side - mps-side ?to - location ?to-side - mps-side)
    :precondition (and (self ?r) (at ?r ?from ?from-side))
    :effect (and (not (at ?r ?from ?from-side)) (at ?r ?to ?to-side)))

  (:action go-wait
    :parameters (?r - robot ?from - location ?from-side - mps-side ?to - waitpoint)
    :precondition (and (self ?r) (at ?r ?from ?from-side))
    :effect (and (not (at ?r ?from ?from-side)) (at ?r ?to WAIT)))

  (:action wait
    :parameters (?r - robot ?at - location ?side - mps-side)
    :precondition (and (self ?r) (at ?r ?at ?side))
    :effect (and))

  ; ---------------------------------------------------------------- workpiece handling
  (:action wp-get
    :parameters (?r - robot ?wp - workpiece ?m - mps ?side - mps-side)
    :precondition (and (self ?r) (at ?r ?m ?side) (can-hold ?r) (wp-at ?wp ?m ?side) (wp-usable ?wp)
                       (mps-state ?m READY-AT-OUTPUT))
    :effect (and (holding ?r ?wp) (not (can-hold ?r)) (not (wp-at ?wp ?m ?side)) (mps-side-free ?m ?side)
                 (not (mps-state ?m READY-AT-OUTPUT)) (mps-state ?m IDLE)))

  (:action wp-get-shelf
    :parameters (?r - robot ?cc - cap-carrier ?m - mps ?spot - shelf-spot)
    :precondition (and (self ?r) (at ?r ?m INPUT) (can-hold ?r) (wp-on-shelf ?cc ?m ?spot))
    :effect (and (holding ?r ?cc) (not (can-hold ?r)) (not (wp-on-shelf ?cc ?m ?spot)) (spot-free ?m ?spot)
                 (wp-usable ?cc)))

  (:action wp-put
    :parameters (?r - robot ?wp - workpiece ?m - mps)
    :precondition (and (self ?r) (at ?r ?m INPUT) (holding ?r ?wp) (mps-side-free ?m INPUT) (mps-state ?m IDLE))
    :effect (and (wp-at ?wp ?m INPUT) (not (holding ?r ?wp)) (can-hold ?r) (not (mps-side-free ?m INPUT))))

  (:action wp-put-slide-cc
    :parameters (?r - robot ?wp - workpiece ?m - mps ?rs-before ?rs-after - ring-num)
    :precondition (and (self ?r) (mps-type ?m RS) (not (mps-state ?m BROKEN)) (at ?r ?m INPUT)
                       (holding ?r ?wp) (rs-filled-with ?m ?rs-before) (rs-inc ?rs-before ?rs-after))
    :effect (and (not (holding ?r ?wp)) (can-hold ?r) (not (wp-usable ?wp))
                 (not (rs-filled-with ?m ?rs-before)) (rs-filled-with ?m ?rs-after)))

  (:action wp-discard
    :parameters (?r - robot ?cc - workpiece)
    :precondition (and (self ?r) (holding ?r ?cc))
    :effect (and (not (holding ?r ?cc)) (can-hold ?r) (not (wp-usable ?cc)) (wp-unused ?cc)))

  ; ---------------------------------------------------------------- machine instructions
  (:action prepare-bs
    :parameters (?r - robot ?m - mps ?side - mps-side ?bc - base-color)
    :precondition (and (self ?r) (mps-type ?m BS) (mps-state ?m IDLE) (locked ?m))
    :effect (and (not (mps-state ?m IDLE)) (mps-state ?m READY-AT-OUTPUT)
                 (bs-prepared-color ?m ?bc) (bs-prepared-side ?m ?side)))

  (:action prepare-cs
    :parameters (?r - robot ?m - mps ?op - cs-operation)
    :precondition (and (self ?r) (mps-type ?m CS) (mps-state ?m IDLE) (locked ?m) (cs-can-perform ?m ?op))
    :effect (and (not (mps-state ?m IDLE)) (mps-state ?m READY-AT-OUTPUT)
                 (cs-prepared-for ?m ?op) (not (cs-can-perform ?m ?op))))

  (:action prepare-rs
    :parameters (?r - robot ?m - mps ?rc - ring-color ?rs-before ?rs-after ?r-req - ring-num)
    :precondition (and (self ?r) (mps-type ?m RS) (mps-state ?m IDLE) (locked ?m)
                       (rs-ring-spec ?m ?rc ?r-req) (rs-filled-with ?m ?rs-before)
                       (rs-sub ?rs-before ?r-req ?rs-after))
    :effect (and (not (mps-state ?m IDLE)) (mps-state ?m READY-AT-OUTPUT) (rs-prepared-color ?m ?rc)))

  (:action prepare-ds
    :parameters (?r - robot ?m - mps ?ord - order)
    :precondition (and (self ?r) (mps-type ?m DS) (mps-state ?m IDLE) (locked ?m))
    :effect (and (not (mps-state ?m IDLE)) (mps-state ?m PREPARED) (ds-prepared-order ?m ?ord)))

  (:action prepare-ss
    :parameters (?r - robot ?m - mps ?op - ss-operation ?wp - workpiece)
    :precondition (and (self ?r) (mps-type ?m SS) (mps-state ?m IDLE))
    :effect (and (not (mps-state ?m IDLE)) (mps-state ?m READY-AT-OUTPUT) (ss-prepared-for ?m ?op ?wp)))

  (:action reset-mps
    :parameters (?r - robot ?m - mps)
    :precondition (and (self ?r))
    :effect (and (mps-state ?m BROKEN)))

  ; ---------------------------------------------------------------- machine processes (exogenous)
  (:action bs-dispense
    :parameters (?r - robot ?m - mps ?side - mps-side ?wp - workpiece ?basecol - base-color)
    :precondition (and (mps-type ?m BS) (or (mps-state ?m PROCESSING) (mps-state ?m READY-AT-OUTPUT))
                       (locked ?m) (bs-prepared-color ?m ?basecol) (bs-prepared-side ?m ?side)
                       (wp-base-color ?wp BASE_NONE) (wp-unused ?wp) (wp-spawned-for ?wp ?r) (self ?r)
                       (mps-side-free ?m ?side))
    :effect (and (wp-at ?wp ?m ?side) (not (mps-side-free ?m ?side))
                 (not (wp-base-color ?wp BASE_NONE)) (wp-base-color ?wp ?basecol)
                 (wp-usable ?wp) (not (wp-unused ?wp)) (not (wp-spawned-for ?wp ?r))
                 (not (bs-prepared-color ?m ?basecol)) (not (bs-prepared-side ?m ?side))))

  (:action cs-retrieve-cap
    :parameters (?m - mps ?cc - cap-carrier ?capcol - cap-color)
    :precondition (and (mps-type ?m CS) (or (mps-state ?m PROCESSING) (mps-state ?m READY-AT-OUTPUT))
                       (locked ?m) (cs-prepared-for ?m RETRIEVE_CAP) (wp-at ?cc ?m INPUT)
                       (wp-cap-color ?cc ?capcol) (not (= ?capcol CAP_NONE)) (mps-side-free ?m OUTPUT))
    :effect (and (not (wp-at ?cc ?m INPUT)) (mps-side-free ?m INPUT)
                 (wp-at ?cc ?m OUTPUT) (not (mps-side-free ?m OUTPUT))
                 (not (wp-cap-color ?cc ?capcol)) (wp-cap-color ?cc CAP_NONE)
                 (cs-buffered ?m ?capcol) (not (cs-prepared-for ?m RETRIEVE_CAP)) (cs-can-perform ?m MOUNT_CAP)))

  (:action cs-mount-cap
    :parameters (?m - mps ?wp - workpiece ?capcol - cap-color)
    :precondition (and (mps-type ?m CS) (or (mps-state ?m PROCESSING) (mps-state ?m READY-AT-OUTPUT))
                       (locked ?m) (cs-prepared-for ?m MOUNT_CAP) (cs-buffered ?m ?capcol)
                       (wp-at ?wp ?m INPUT) (wp-cap-color ?wp CAP_NONE) (mps-side-free ?m OUTPUT))
    :effect (and (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (wp-at ?wp ?m OUTPUT) (not (mps-side-free ?m OUTPUT))
                 (not (wp-cap-color ?wp CAP_NONE)) (wp-cap-color ?wp ?capcol)
                 (not (cs-buffered ?m ?capcol)) (not (cs-prepared-for ?m MOUNT_CAP)) (cs-can-perform ?m RETRIEVE_CAP)))

  (:action rs-mount-ring1
    :parameters (?m - mps ?wp - workpiece ?col - ring-color ?rs-before ?rs-after ?r-req - ring-num)
    :precondition (and (mps-type ?m RS) (or (mps-state ?m PROCESSING) (mps-state ?m READY-AT-OUTPUT))
                       (locked ?m) (wp-at ?wp ?m INPUT) (mps-side-free ?m OUTPUT)
                       (wp-ring1-color ?wp RING_NONE) (wp-cap-color ?wp CAP_NONE)
                       (rs-prepared-color ?m ?col) (rs-ring-spec ?m ?col ?r-req)
                       (rs-filled-with ?m ?rs-before) (rs-sub ?rs-before ?r-req ?rs-after))
    :effect (and (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (wp-at ?wp ?m OUTPUT) (not (mps-side-free ?m OUTPUT))
                 (not (wp-ring1-color ?wp RING_NONE)) (wp-ring1-color ?wp ?col)
                 (not (rs-prepared-color ?m ?col))
                 (not (rs-filled-with ?m ?rs-before)) (rs-filled-with ?m ?rs-after)))

  (:action rs-mount-ring2
    :parameters (?m - mps ?wp - workpiece ?col ?col1 - ring-color ?rs-before ?rs-after ?r-req - ring-num)
    :precondition (and (mps-type ?m RS) (or (mps-state ?m PROCESSING) (mps-state ?m READY-AT-OUTPUT))
                       (locked ?m) (wp-at ?wp ?m INPUT) (mps-side-free ?m OUTPUT)
                       (wp-ring1-color ?wp ?col1) (not (= ?col1 RING_NONE))
                       (wp-ring2-color ?wp RING_NONE) (wp-cap-color ?wp CAP_NONE)
                       (rs-prepared-color ?m ?col) (rs-ring-spec ?m ?col ?r-req)
                       (rs-filled-with ?m ?rs-before) (rs-sub ?rs-before ?r-req ?rs-after))
    :effect (and (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (wp-at ?wp ?m OUTPUT) (not (mps-side-free ?m OUTPUT))
                 (not (wp-ring2-color ?wp RING_NONE)) (wp-ring2-color ?wp ?col)
                 (not (rs-prepared-color ?m ?col))
                 (not (rs-filled-with ?m ?rs-before)) (rs-filled-with ?m ?rs-after)))

  (:action rs-mount-ring3
    :parameters (?m - mps ?wp - workpiece ?col ?col1 ?col2 - ring-color ?rs-before ?rs-after ?r-req - ring-num)
    :precondition (and (mps-type ?m RS) (or (mps-state ?m PROCESSING) (mps-state ?m READY-AT-OUTPUT))
                       (locked ?m) (wp-at ?wp ?m INPUT) (mps-side-free ?m OUTPUT)
                       (wp-ring1-color ?wp ?col1) (not (= ?col1 RING_NONE))
                       (wp-ring2-color ?wp ?col2) (not (= ?col2 RING_NONE))
                       (wp-ring3-color ?wp RING_NONE) (wp-cap-color ?wp CAP_NONE)
                       (rs-prepared-color ?m ?col) (rs-ring-spec ?m ?col ?r-req)
                       (rs-filled-with ?m ?rs-before) (rs-sub ?rs-before ?r-req ?rs-after))
    :effect (and (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (wp-at ?wp ?m OUTPUT) (not (mps-side-free ?m OUTPUT))
                 (not (wp-ring3-color ?wp RING_NONE)) (wp-ring3-color ?wp ?col)
                 (not (rs-prepared-color ?m ?col))
                 (not (rs-filled-with ?m ?rs-before)) (rs-filled-with ?m ?rs-after)))

  (:action fulfill-order-c0
    :parameters (?ord - order ?wp - workpiece ?m - mps ?g - ds-gate ?basecol - base-color ?capcol - cap-color)
    :precondition (and (mps-type ?m DS) (wp-at ?wp ?m INPUT) (wp-usable ?wp) (locked ?m)
                       (ds-prepared-order ?m ?ord) (order-complexity ?ord C0)
                       (order-base-color ?ord ?basecol) (wp-base-color ?wp ?basecol)
                       (order-cap-color ?ord ?capcol) (wp-cap-color ?wp ?capcol)
                       (wp-ring1-color ?wp RING_NONE))
    :effect (and (order-fulfilled ?ord) (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (not (wp-usable ?wp)) (not (ds-prepared-order ?m ?ord))))

  (:action fulfill-order-c1
    :parameters (?ord - order ?wp - workpiece ?m - mps ?g - ds-gate ?basecol - base-color ?capcol - cap-color
                 ?ring1col - ring-color)
    :precondition (and (mps-type ?m DS) (wp-at ?wp ?m INPUT) (wp-usable ?wp) (locked ?m)
                       (ds-prepared-order ?m ?ord) (order-complexity ?ord C1)
                       (order-base-color ?ord ?basecol) (wp-base-color ?wp ?basecol)
                       (order-ring1-color ?ord ?ring1col) (wp-ring1-color ?wp ?ring1col)
                       (wp-ring2-color ?wp RING_NONE)
                       (order-cap-color ?ord ?capcol) (wp-cap-color ?wp ?capcol))
    :effect (and (order-fulfilled ?ord) (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (not (wp-usable ?wp)) (not (ds-prepared-order ?m ?ord))))

  (:action fulfill-order-c2
    :parameters (?ord - order ?wp - workpiece ?m - mps ?g - ds-gate ?basecol - base-color ?capcol - cap-color
                 ?ring1col ?ring2col - ring-color)
    :precondition (and (mps-type ?m DS) (wp-at ?wp ?m INPUT) (wp-usable ?wp) (locked ?m)
                       (ds-prepared-order ?m ?ord) (order-complexity ?ord C2)
                       (order-base-color ?ord ?basecol) (wp-base-color ?wp ?basecol)
                       (order-ring1-color ?ord ?ring1col) (wp-ring1-color ?wp ?ring1col)
                       (order-ring2-color ?ord ?ring2col) (wp-ring2-color ?wp ?ring2col)
                       (wp-ring3-color ?wp RING_NONE)
                       (order-cap-color ?ord ?capcol) (wp-cap-color ?wp ?capcol))
    :effect (and (order-fulfilled ?ord) (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (not (wp-usable ?wp)) (not (ds-prepared-order ?m ?ord))))

  (:action fulfill-order-c3
    :parameters (?ord - order ?wp - workpiece ?m - mps ?g - ds-gate ?basecol - base-color ?capcol - cap-color
                 ?ring1col ?ring2col ?ring3col - ring-color)
    :precondition (and (mps-type ?m DS) (wp-at ?wp ?m INPUT) (wp-usable ?wp) (locked ?m)
                       (ds-prepared-order ?m ?ord) (order-complexity ?ord C3)
                       (order-base-color ?ord ?basecol) (wp-base-color ?wp ?basecol)
                       (order-ring1-color ?ord ?ring1col) (wp-ring1-color ?wp ?ring1col)
                       (order-ring2-color ?ord ?ring2col) (wp-ring2-color ?wp ?ring2col)
                       (order-ring3-color ?ord ?ring3col) (wp-ring3-color ?wp ?ring3col)
                       (order-cap-color ?ord ?capcol) (wp-cap-color ?wp ?capcol))
    :effect (and (order-fulfilled ?ord) (not (wp-at ?wp ?m INPUT)) (mps-side-free ?m INPUT)
                 (not (wp-usable ?wp)) (not (ds-prepared-order ?m ?ord))))

  ; ---------------------------------------------------------------- storage station
  (:action ss-store-wp
    :parameters (?r - robot ?m - mps ?wp - workpiece)
    :precondition (and (self ?r) (mps-type ?m SS))
    :effect (and (ss-stored-wp ?m ?wp)))

  (:action ss-retrieve-c0
    :parameters (?m - mps ?wp - workpiece ?ord - order ?basecol - base-color ?capcol - cap-color)
    :precondition (and (mps-type ?m SS) (or (mps-state ?m PROCESSING) (mps-state ?m READY-AT-OUTPUT))
                       (ss-prepared-for ?m RETRIEVE ?wp) (ss-stored-wp ?m ?wp) (mps-side-free ?m OUTPUT)
                       (wp-base-color ?wp ?basecol) (wp-cap-color ?wp ?capcol))
    :effect (and (wp-at ?wp ?m OUTPUT) (not (mps-side-free ?m OUTPUT)) (not (ss-stored-wp ?m ?wp))
                 (not (ss-prepared-for ?m RETRIEVE ?wp)) (wp-usable ?wp)))

  ; ---------------------------------------------------------------- world-model actions
  (:action spawn-wp
    :parameters (?wp - workpiece ?r - robot)
    :precondition (and (not (wp-usable ?wp)))
    :effect (and (wp-spawned-for ?wp ?r) (wp-unused ?wp) (wp-base-color ?wp BASE_NONE)
                 (wp-ring1-color ?wp RING_NONE) (wp-ring2-color ?wp RING_NONE) (wp-ring3-color ?wp RING_NONE)
                 (wp-cap-color ?wp CAP_NONE)))

  (:action refill-shelf
    :parameters (?m - mps ?spot - shelf-spot ?cc - cap-carrier ?col - cap-color)
    :precondition (and (mps-type ?m CS) (spot-free ?m ?spot) (locked ?m))
    :effect (and (not (spot-free ?m ?spot)) (wp-on-shelf ?cc ?m ?spot) (wp-cap-color ?cc ?col)
                 (wp-base-color ?cc BASE_CLEAR) (wp-ring1-color ?cc RING_NONE) (wp-ring2-color ?cc RING_NONE)
                 (wp-ring3-color ?cc RING_NONE)))

  (:action request-cs-mount-cap
    :parameters (?r - robot ?m - mps ?wp - workpiece ?capcol - cap-color)
    :precondition (and (self ?r))
    :effect (and))

  (:action request-cs-retrieve-cap
    :parameters (?r - robot ?m - mps ?cc - cap-carrier ?capcol - cap-color)
    :precondition (and (self ?r))
    :effect (and))

  (:action request-rs-mount-ring
    :parameters (?r - robot ?m - mps ?wp - workpiece ?ring-pos - ring-num ?col - ring-color
                 ?rs-before ?rs-after ?r-req - ring-num)
    :precondition (and (self ?r))
    :effect (and))

  (:action send-beacon
    :parameters ()
    :precondition (and)
    :effect (and))

  (:action expire-locks
    :parameters (?r - robot)
    :precondition (and (self ?r))
    :effect (and))

  (:action move-node
    :parameters (?r - robot ?node - object)
    :precondition (and (self ?r))
    :effect (and))

  (:action explore-zone
    :parameters (?r - robot ?z - zone)
    :precondition (and (self ?r))
    :effect (and))

  ; ---------------------------------------------------------------- locks
  (:action lock
    :parameters (?name - object)
    :precondition (and)
    :effect (and (locked ?name)))

  (:action one-time-lock
    :parameters (?name - object)
    :precondition (and)
    :effect (and (locked ?name)))

  (:action unlock
    :parameters (?name - object)
    :precondition (and (locked ?name))
    :effect (and (not (locked ?name))))

  (:action eventually-unlock
    :parameters (?name - object)
    :precondition (and (locked ?name))
    :effect (and (not (locked ?name))))

  (:action location-lock
    :parameters (?loc - mps ?side - mps-side)
    :precondition (and)
    :effect (and (location-locked ?loc ?side)))

  (:action location-unlock
    :parameters (?loc - mps ?side - mps-side)
    :precondition (and (location-locked ?loc ?side))
    :effect (and (not (location-locked ?loc ?side)))))
