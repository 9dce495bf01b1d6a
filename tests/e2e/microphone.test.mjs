// Tier 4: the microphone. Chromium's fake capture device stands in for one: with the permission
// granted the page dances to it; with it denied (CDP Browser.setPermission) the visitor gets a
// message saying so, and a song dances after it. No --use-fake-ui-for-media-stream: it grants
// every request whatever the permission says.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

let session, page, errors, scratch;

before(async () => {
  session = await startScratchSession('microphone', { browserArgs: ['--use-fake-device-for-media-stream'] });
  ({ page, errors, scratch } = session);
});

after(() => session?.close());

const state = () => page.evaluate(() => window.grooveNetDebug.state());

test('the microphone feeds the analysis and the dance', async () => {
  await session.context.grantPermissions(['microphone'], { origin: new URL(session.url).origin });
  await page.click('#microphone');
  await page.waitForFunction(() => window.grooveNetDebug.state().source === 'microphone', null, { timeout: 10000 });
  assert.match((await state()).status, /Listening to the microphone/);
  await page.waitForFunction(() => window.grooveNetDebug.danceFrames() >= 20, null, { timeout: 10000 });
  assert.equal(await page.isDisabled('#record'), true, 'recording is for songs: the microphone is not played back');
  await page.click('#stop');
  assert.equal((await state()).playback, 'stopped');
});

test('a denied microphone gets a message, and a song dances after it', async () => {
  // The page's browser context is Playwright's own, not the browser's default: name it.
  const { targetInfo } = await (await session.context.newCDPSession(page)).send('Target.getTargetInfo');
  const cdp = await session.browser.newBrowserCDPSession();
  await cdp.send('Browser.setPermission', { permission: { name: 'microphone' }, setting: 'denied', origin: new URL(session.url).origin, browserContextId: targetInfo.browserContextId });
  await page.click('#microphone');
  await page.waitForFunction(() => window.grooveNetDebug.state().error, null, { timeout: 10000 });
  const s = await state();
  assert.match(s.status, /the microphone was denied: allow it in the browser's settings for this site/);
  assert.equal(s.playback, 'stopped');
  const song = writeWav(path.join(scratch, 'after-denial.wav'), { seconds: 6, sample: songSample(2) });
  await page.setInputFiles('#file-input', song);
  await waitForDance(page, 'after-denial.wav', 10);
  assert.equal((await state()).error, false);
  await page.click('#stop');
});

test('the page logged no errors with the microphone', () => {
  assert.deepEqual(errors, []);
});
