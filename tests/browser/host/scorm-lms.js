// Test LMS: lms.launch(src, cmi) starts a SCORM 1.2 session whose CMI data
// starts as `cmi` (what an LMS hands a SCO: the learner id, on a return
// "entry": "resume" and the suspend_data kept) and opens the SCO at `src`;
// lms.cmi() is what the LMS has recorded, lms.calls the run-time calls made;
// lms.leave() navigates the frame away, as closing the activity does.
(function () {
  'use strict';
  const frame = document.getElementById('sco');
  const lms = { calls: [] };
  lms.launch = (src, cmi) => {
    const api = new Scorm12API({ logLevel: 4 });  // 4: errors only; a refused value is a console error
    if (cmi) api.loadFromJSON(cmi);
    for (const name of ['LMSInitialize', 'LMSCommit', 'LMSFinish']) api.on(name, () => lms.calls.push(name));
    lms.calls.length = 0;
    window.API = api;
    frame.src = src;
  };
  lms.cmi = () => window.API.renderCMIToJSONObject().cmi;
  lms.leave = () => { frame.src = 'about:blank'; };
  window.lms = lms;
})();
