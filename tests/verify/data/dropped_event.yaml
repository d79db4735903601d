# Broken plan variant (test data for tests/verify/broken_plans_test.cc): `allocate` sends AllocationRequest, but its
# transition waits for PathResponse: the AllocationResponse is dropped and `allocated` never fires.
flotilla_plan: 1
name: dropped_event
description: a request whose reply nobody waits for
places:
  - name: start
    start: true
    outputs:
      - event: OperatorSelectBoatList
        fields: {prompt: "Select the boats"}
  - name: allocate
    suppress: [unrequested_reply]
    outputs:
      - event: AllocationRequest
  - name: end
    end: true
transitions:
  - name: boats_selected
    inputs: [OperatorSelectsBoatList]
    from: {start: [">= 1 G", all RT]}
    to: {allocate: [take all RT, take 1 G]}
  - name: allocated
    inputs: [PathResponse]       # the fault: the reply to AllocationRequest is AllocationResponse
    from: {allocate: ">= 1 G"}
    to: {end: [take all P, take 1 G]}
