// Tier 4: privacy and offline. The page requests nothing but its own files (every request of the
// page, its workers and its service worker is checked), only reads them (GET, no body: the song
// never leaves the machine, it is a File decoded in the page), says so, and once loaded it
// dances to a second song with the network cut and the server gone, and reloads offline.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import path from 'node:path';
import { startScratchSession, waitForDance } from './browser.mjs';
import { songSample, writeWav } from './wav.mjs';

let session, page, errors, scratch, songs;

before(async () => {
  session = await startScratchSession('offline');
  ({ page, errors, scratch } = session);
  songs = [1, 2].map((k) => writeWav(path.join(scratch, `private-song-${k}.wav`), { seconds: 6, sample: songSample(k + 6) }));
});

after(() => session?.close());

test('the page says that the music never leaves the machine', async () => {
  assert.match(await page.textContent('#privacy'), /Your music never leaves this machine/);
});

test('a song dances, and every request went to the page\'s own origin, as a GET without a body', async () => {
  await page.setInputFiles('#file-input', songs[0]);
  await waitForDance(page, path.basename(songs[0]), 20);
  await page.click('#stop');
  const { requests, url } = session;
  assert.ok(requests.length > 5, `${requests.length} requests`);
  const foreign = requests.filter((r) => !r.url.startsWith(url) && !/^(data|blob):/.test(r.url));
  assert.deepEqual(foreign, [], 'requests to other origins');
  assert.deepEqual(requests.filter((r) => r.method !== 'GET' || r.postData > 0), [], 'requests that send something');
  assert.deepEqual(requests.filter((r) => r.url.includes('private-song')), [], 'the song was requested or sent');
  console.log(`# ${requests.length} requests, all GET to ${url}: ${[...new Set(requests.map((r) => new URL(r.url).pathname))].join(' ')}`);
});

test('with the network cut and the server stopped, a second song still dances, and the page reloads', async () => {
  assert.equal(await page.evaluate(() => window.grooveNetDebug.offlineReady()), true, 'the service worker did not take over');
  await session.context.setOffline(true);
  await session.stopServer();
  const before = session.requests.length;
  await page.setInputFiles('#file-input', songs[1]);
  await waitForDance(page, path.basename(songs[1]), 20);
  await page.click('#stop');
  await page.reload();
  await page.evaluate(() => window.grooveNetDebug.ready);
  await page.waitForFunction(() => window.grooveNetDebug.state().status.startsWith('Ready'), null, { timeout: 10000 });
  await page.setInputFiles('#file-input', songs[0]);
  await waitForDance(page, path.basename(songs[0]), 10);
  await page.click('#stop');
  const afterCut = session.requests.slice(before);
  assert.deepEqual(afterCut.filter((r) => !r.url.startsWith(session.url) && !/^(data|blob):/.test(r.url)), []);
});

test('the page logged no errors before the network was cut', () => {
  // Offline, the service worker's own tries at the network fail by design: they are not counted.
  assert.deepEqual(errors.filter((e) => !/request failed|ERR_INTERNET_DISCONNECTED|Failed to fetch/.test(e)), []);
});
